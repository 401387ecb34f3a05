#include "boundaryModel.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(boundaryModel, 0);
    defineRunTimeSelectionTable(boundaryModel, dictionary);
}


Foam::autoPtr<Foam::boundaryModel> Foam::boundaryModel::New
(
    const dictionary& dict,
    const polyMesh& mesh
)
{
    return selectModel<boundaryModel>(dict, "boundary", mesh);
}
