#include "noDensityDiffusion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace densityDiffusionModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(densityDiffusionModel, none, dictionary);
}
}

