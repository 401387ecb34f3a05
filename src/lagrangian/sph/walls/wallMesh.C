#include "wallMesh.H"
#include "OSspecific.H"

Foam::wallMesh::wallMesh(const polyMesh& mesh)
:
    mesh_(mesh)
{
    if (!Pstream::parRun()) return;
    const Time& runTime = mesh.time();
    const fileName root(runTime.rootPath()/runTime.globalCaseName());
    if (!isFile(root/"constant"/"polyMesh"/"faces") && !isFile(root/"constant"/"polyMesh"/"faces.gz"))
    {
        FatalErrorInFunction
            << "a parallel run samples the walls on the undecomposed mesh: "
            << root/"constant"/"polyMesh" << " is missing (decomposePar"
            << " leaves it; keep it, or run blockMesh there again)"
            << exit(FatalError);
    }
    time_.reset
    (
        new Time
        (
            Time::controlDictName, runTime.rootPath(), runTime.globalCaseName(),
            "system", "constant", false, false
        )
    );
    global_.reset
    (
        new polyMesh
        (
            IOobject
            (
                polyMesh::defaultRegion, time_->constant(), *time_,
                IOobject::MUST_READ, IOobject::NO_WRITE
            )
        )
    );
}
