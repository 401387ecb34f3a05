/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Application
    sphInit

Description
    Seeds an SPH cloud from system/sphInitDict: boxes, spheres, cylinders
    and closed surfaces (constant/triSurface, CGAL inside test) filled at
    spacing dx on a lattice or jittered lattice (`stride n` in a region:
    every n-th lattice point, a sparse region of the same particle mass),
    and Gaussian blobs of N particles. Lattice masses are calibrated so that the kernel sum of a
    full lattice gives exactly rho0. Every input is checked before anything
    is written.

Usage
    sphInit [-cloud name]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "keywords.H"
#include "inputScan.H"
#include "readEnum.H"
#include "Cloud.H"
#include "sphParticle.H"
#include "sphCloud.H"
#include "sphKernel.H"
#include "Random.H"
#include "HashSet.H"
#include "Enum.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "targetSurface.H"
#include "surfaceCheck.H"
#include "machineMemory.H"
#include "safeTimeWrite.H"

using namespace Foam;

namespace
{

enum class latticeType { cartesian, jittered };
const Enum<latticeType> latticeNames
({
    { latticeType::cartesian, "cartesian" },
    { latticeType::jittered, "jittered" },
});

const wordList regionTypes({"box", "sphere", "cylinder", "surface", "gaussian"});

struct seeds
{
    DynamicList<point> x;
    DynamicList<vector> U;
    DynamicList<scalar> m;
};

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Seed an SPH cloud from system/sphInitDict");
    argList::addOption("cloud", "name", "cloud name (default: from dictionary or sph)");

    // Serial only: each processor would see a part of the case alone
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    inputScan::file(runTime.path()/runTime.system()/"sphInitDict");
    IOdictionary initDict
    (
        IOobject("sphInitDict", runTime.system(), mesh, IOobject::MUST_READ)
    );
    const word cloudName
    (
        args.getOrDefault<word>
        (
            "cloud", keywords::getOrDefault<word>(initDict, "cloud", "sph")
        )
    );
    inputScan::file(runTime.path()/runTime.constant()/(cloudName + "Properties"));
    IOdictionary cloudDict
    (
        IOobject
        (
            cloudName + "Properties", runTime.constant(), mesh,
            IOobject::MUST_READ
        )
    );

    const scalar dx = keywords::get<scalar>(initDict, "dx");
    if (dx <= 0)
    {
        FatalIOErrorInFunction(initDict)
            << "dx must be positive, not " << dx << exit(FatalIOError);
    }
    const scalar hByDx = keywords::getOrDefault<scalar>(initDict, "hByDx", 1.3);
    if (hByDx < 0.8 || hByDx > 3)
    {
        FatalIOErrorInFunction(initDict)
            << "hByDx = " << hByDx << " is out of range [0.8, 3]: below it"
            << " particles have too few neighbours, above it the cost grows"
            << " as (h/dx)^d for no gain" << exit(FatalIOError);
    }
    const scalar h = hByDx*dx;
    const scalar rho0 = sphCloud::restDensity(cloudDict);

    // 2D meshes: lattice in the plane, particles on the mid-plane
    const label nDim = mesh.nSolutionD();
    label emptyDir = -1;
    const boundBox& bb = mesh.bounds();
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh.solutionD()[d] < 0) emptyDir = d;
    }
    autoPtr<sphKernel> kernel
    (
        sphKernel::New(keywords::subDict(cloudDict, "kernel"), nDim)
    );
    const scalar mLattice = kernel->latticeMass(rho0, dx, h);

    const latticeType lattice =
        readEnum(latticeNames, "lattice", initDict, latticeType::cartesian);
    const scalar jitter =
        keywords::getOrDefault<scalar>
        (
            initDict, "jitter", lattice == latticeType::jittered ? 0.1 : 0
        );
    if (lattice != latticeType::jittered && jitter != 0)
    {
        FatalIOErrorInFunction(initDict)
            << "jitter " << jitter << " applies to lattice jittered (the"
            << " lattice here is cartesian)" << exit(FatalIOError);
    }
    if (!(jitter >= 0 && jitter <= 0.5))
    {
        FatalIOErrorInFunction(initDict)
            << "jitter " << jitter << " is out of range [0, 0.5]: the largest"
            << " displacement from a lattice point, in spacings dx (default"
            << " 0.1; above 0.5 neighbours could swap)" << exit(FatalIOError);
    }
    Random rnd(keywords::getOrDefault<label>(initDict, "seed", 1));

    seeds s;
    HashSet<FixedList<label, 3>, FixedList<label, 3>::Hash<>> used;
    const point origin = bb.min() + 0.5*dx*vector::one;
    auto project = [&](point p)
    {
        if (emptyDir >= 0) p[emptyDir] = 0.5*(bb.min()[emptyDir] + bb.max()[emptyDir]);
        return p;
    };

    // What sphFoam will hold per particle (seeding itself needs less),
    // estimated per region before it is filled
    double estimate = 0;
    auto checkMemory = [&](const dictionary& rd, const word& region, const double n)
    {
        estimate += n;
        machineMemory::check
        (
            rd, estimate, machineMemory::bytesPerParticle, "particles",
            "region " + region + " at dx " + std::to_string(dx)
          + " (with the regions before it): check dx in sphInitDict"
        );
    };

    #include "seedRegions.H"

    if (s.x.empty())
    {
        FatalIOErrorInFunction(regions)
            << "no particles seeded: regions " << regions.toc() << " hold no"
            << " lattice point at dx " << dx << " (a region smaller than dx,"
            << " or outside the lattice?)" << exit(FatalIOError);
    }

    Cloud<sphParticle> cloud(mesh, cloudName, IDLList<sphParticle>());
    forAll(s.x, i)
    {
        sphParticle* p =
            new sphParticle(mesh, s.x[i], mesh.cellTree().findInside(s.x[i]));
        p->U() = s.U[i];
        p->rho() = rho0;
        p->h() = h;
        p->mass() = s.m[i];
        p->origId() = i;
        cloud.addParticle(p);
    }
    keywords::check(initDict);
    // Staged: a killed sphInit leaves the cloud as it was, or the new one
    safeTimeWrite::write(runTime, [&]{ cloud.write(); }, true);

    Info<< nl << "Wrote " << cloud.size() << " particles of cloud "
        << cloudName << " to " << runTime.timeName() << "/lagrangian/"
        << cloudName << " (" << nDim << "D, dx " << dx << ", h " << h
        << ", lattice mass " << mLattice << ")" << nl << nl << "End" << nl
        << endl;

    return 0;
}
