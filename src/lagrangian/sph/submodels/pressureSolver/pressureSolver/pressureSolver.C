#include "pressureSolver.H"
#include "sphCloud.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(pressureSolver, 0);
    defineRunTimeSelectionTable(pressureSolver, dictionary);
}


Foam::autoPtr<Foam::pressureSolver> Foam::pressureSolver::New(sphCloud& cloud)
{
    dictionary wcsph;
    wcsph.add("type", "wcsph");
    const dictionary& dict = cloud.dict();
    autoPtr<pressureSolver> solver
    (
        selectModel<pressureSolver>
        (
            dict.found("pressureSolver") ? dict.subDict("pressureSolver") : wcsph,
            "pressureSolver",
            cloud
        )
    );
    solver->start();
    return solver;
}
