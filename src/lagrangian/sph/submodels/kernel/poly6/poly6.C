#include "poly6.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(poly6, 0);
    addToRunTimeSelectionTable(sphKernel, poly6, dictionary);
}
}
