#include "noShifting.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace shiftingModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(shiftingModel, none, dictionary);
}
}
