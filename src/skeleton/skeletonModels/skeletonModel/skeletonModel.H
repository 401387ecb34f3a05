/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::skeletonModel

Description
    Base of the run-time selectable skeleton extractors (type keyword):
        reebGraph       slabs, components and their adjacency (Table 4-1)
        levelCentroids  one vertex centroid per level (Table 4-2)
        meanCurvature   CGAL's mean-curvature-flow skeleton
        pathLine        K arc-length samples along a user path
    Surface models read `surface <file>;` from constant/triSurface (the
    directory given to New).

SourceFiles
    skeletonModel.C

\*---------------------------------------------------------------------------*/

#ifndef skeletonModel_H
#define skeletonModel_H

#include "skeleton.H"
#include "levelPlanes.H"
#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class skeletonModel
{
protected:

    const dictionary dict_;
    const fileName surfaceDir_;

    //- The target (surface models), read when the model is constructed
    //  so that extract() times the algorithm alone
    std::shared_ptr<const targetSurface> surface_;

    //- Check the level settings (levels, direction), then read the target
    //  named by `surface` under surfaceDir into surface_: a bad setting
    //  fails before a large surface is read
    void readSurface(const label defaultLevels = -1);

    //- The level planes of dict_ spanning surf along their direction
    levelPlanes planes(const targetSurface& surf, const label defaultLevels = -1) const;

public:

    TypeName("skeletonModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        skeletonModel,
        dictionary,
        (const dictionary& dict, const fileName& surfaceDir),
        (dict, surfaceDir)
    );

    skeletonModel(const dictionary& dict, const fileName& surfaceDir);

    static autoPtr<skeletonModel> New
    (
        const dictionary& dict,
        const fileName& surfaceDir
    );

    virtual ~skeletonModel() = default;

    //- Build the skeleton
    virtual skeleton extract() const = 0;
};

} // End namespace Foam

#endif
