#include "sphIntegrator.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(sphIntegrator, 0);
    defineRunTimeSelectionTable(sphIntegrator, dictionary);
}


Foam::autoPtr<Foam::sphIntegrator> Foam::sphIntegrator::New
(
    const dictionary& dict
)
{
    return selectModel<sphIntegrator>(dict, "integrator");
}
