#include "smoothingLengthModel.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(smoothingLengthModel, 0);
    defineRunTimeSelectionTable(smoothingLengthModel, dictionary);
}


Foam::autoPtr<Foam::smoothingLengthModel> Foam::smoothingLengthModel::New
(
    const dictionary& dict
)
{
    return selectModel<smoothingLengthModel>(dict, "smoothingLength");
}
