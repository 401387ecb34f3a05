/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "skeletonModel.H"
#include "keywords.H"
#include <map>
#include "targetSurface.H"
#include "surfaceCheck.H"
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


Foam::skeletonModel::skeletonModel
(
    const dictionary& dict,
    const fileName& surfaceDir
)
:
    dict_(dict),
    surfaceDir_(surfaceDir)
{}


void Foam::skeletonModel::readSurface(const label defaultLevels)
{
    levelPlanes check(dict_, defaultLevels);
    fileName name(keywords::get<fileName>(dict_, "surface"));
    name.expand();
    const fileName file = name.isAbsolute() ? name : surfaceDir_/name;
    // Models on the same file share one surface while any of them lives
    // (skeletonExtract keeps its models: each surface is read once)
    static std::map<std::string, std::weak_ptr<const targetSurface>> cache;
    std::weak_ptr<const targetSurface>& cached = cache[file];
    surface_ = cached.lock();
    if (!surface_)
    {
        auto read = std::make_shared<const targetSurface>(file, dict_, "surface");
        // Not self-intersecting, shells apart and not nested (several
        // disjoint pieces are fine: a skeleton per piece)
        surfaceCheck::check(*read, dict_, "surface", surfaceCheck::disjointShells);
        surface_ = read;
        cached = surface_;
    }
}


Foam::levelPlanes Foam::skeletonModel::planes
(
    const targetSurface& surf,
    const label defaultLevels
) const
{
    levelPlanes L(dict_, defaultLevels);
    const auto range = surf.heightRange(L.direction());
    L.setRange(range.first, range.second);
    return L;
}


// ************************************************************************* //
