#include "skeletonModel.H"
#include "targetSurface.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(skeletonModel, 0);
    defineRunTimeSelectionTable(skeletonModel, dictionary);
}


Foam::autoPtr<Foam::skeletonModel> Foam::skeletonModel::New
(
    const dictionary& dict,
    const fileName& surfaceDir
)
{
    return selectModel<skeletonModel>(dict, "skeleton", surfaceDir);
}


std::shared_ptr<const Foam::targetSurface> Foam::skeletonModel::readSurface
(
    const dictionary& dict,
    const fileName& surfaceDir
)
{
    fileName name(dict.get<fileName>("surface"));
    name.expand();
    const fileName file = name.isAbsolute() ? name : surfaceDir/name;
    return std::make_shared<const targetSurface>(file, dict, "surface");
}


// ************************************************************************* //
