#include "sphKernel.H"
#include "selectModel.H"

Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const dictionary& dict,
    const label nDim
)
{
    return selectModel<sphKernel>(dict, "kernel", nDim);
}
