#include "dfsph.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace pressureSolvers
{
    defineTypeNameAndDebug(dfsph, 0);
    addToRunTimeSelectionTable(pressureSolver, dfsph, dictionary);
}
}
