#include "mueller2003.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(mueller2003, 0);
    addToRunTimeSelectionTable(sphKernel, mueller2003, dictionary);
}
}
