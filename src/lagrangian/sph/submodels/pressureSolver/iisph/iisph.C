#include "iisph.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace pressureSolvers
{
    defineTypeNameAndDebug(iisph, 0);
    addToRunTimeSelectionTable(pressureSolver, iisph, dictionary);
}
}
