#include "shiftingModel.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(shiftingModel, 0);
    defineRunTimeSelectionTable(shiftingModel, dictionary);
}


Foam::autoPtr<Foam::shiftingModel> Foam::shiftingModel::New
(
    const dictionary& dict
)
{
    dictionary d(dict);
    if (!d.found("type")) d.add("type", word("none"));
    return selectModel<shiftingModel>(d, "shifting");
}
