#include "viscosityKernel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(viscosityKernel, 0);
    addToRunTimeSelectionTable(sphKernel, viscosityKernel, dictionary);
}
}
