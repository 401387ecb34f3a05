#include "noViscosity.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(viscosityModel, none, dictionary);
}
}
