#include "spiky.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(spiky, 0);
    addToRunTimeSelectionTable(sphKernel, spiky, dictionary);
}
}
