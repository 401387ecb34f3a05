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
    targetShape

Description
    Writes the analytic solids named in system/targetShapeDict as closed
    triangle surfaces constant/triSurface/<name>.stl (CGAL's implicit
    surface mesher; edges about `size` long), so cases can make their own
    targets:

        size    0.005;
        shapes
        {
            blob  { type sphere; centre (0 0 0.1); radius 0.05; }
            ring  { type torus;  centre (0 0 0.1); axis (0 1 0); R 0.06; r 0.02; }
        }

    Every shape is made and checked (closed and manifold) before any STL
    is written into constant/triSurface: a bad one leaves the case as it was.

Usage
    targetShape [-size <edge length>]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "keywords.H"
#include "inputScan.H"
#include "Time.H"
#include "IOdictionary.H"
#include "clockTime.H"
#include "targetShape.H"
#include "targetSurface.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"
#include <cstdlib>

using namespace Foam;

// The staging folder, removed however the run ends (a FatalError exits
// without unwinding)
static fileName staging;

static void removeStaging()
{
    if (staging.size()) rmDir(staging, true);
}

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption("size", "scalar", "Edge length (overrides the dictionary)");
    #include "setRootCase.H"
    #include "createTime.H"

    inputScan::file(runTime.path()/runTime.system()/"targetShapeDict");
    IOdictionary dict
    (
        IOobject
        (
            "targetShapeDict",
            runTime.system(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const scalar size = args.getOrDefault<scalar>("size", keywords::get<scalar>(dict, "size"));
    if (size <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "size must be > 0, not " << size << exit(FatalIOError);
    }
    const dictionary& shapes = keywords::subDict(dict, "shapes");
    const fileName dir = runTime.path()/runTime.constant()/"triSurface";

    // Every shape made and checked, and every keyword known, then meshed
    // and checked in a staging folder: only when all are good do they move
    // into triSurface, so a bad shape leaves the case as it was
    PtrList<targetShape> made;
    wordList names;
    for (const entry& e : shapes)
    {
        // Each entry is a shape: its model reads and checks it
        keywords::mark(shapes, e.keyword());
        const dictionary& shapeDict = keywords::subDict(shapes, e.keyword());
        made.append(targetShape::New(shapeDict));
        names.append(e.keyword());
        // About 4 pi R^2/(0.43 size^2) triangles on the bounding sphere: a
        // typo in size would mesh for hours
        const scalar R = made.last().bounds().second, maxTriangles = 5e6;
        const scalar nTriangles = 4*constant::mathematical::pi*sqr(R/size)/0.43;
        if (nTriangles > maxTriangles)
        {
            FatalIOErrorInFunction(dict)
                << "size " << size << ": shape " << e.keyword() << " (bounding"
                << " radius " << R << ") would take about " << nTriangles
                << " triangles, above " << maxTriangles << ": give size >= "
                << R*Foam::sqrt(4*constant::mathematical::pi/(0.43*maxTriangles))
                << exit(FatalIOError);
        }
    }
    keywords::check(dict);

    staging = runTime.path()/runTime.constant()/".targetShape";
    rmDir(staging, true);
    std::atexit(removeStaging);
    forAll(names, i)
    {
        clockTime clock;
        const fileName file = staging/(names[i] + ".stl");
        made[i].writeSTL(size, file);
        // Read it back as a target: closed and manifold, or an error here
        const targetSurface check(file, shapes.subDict(names[i]), "type");
        Info<< "    " << names[i] << ": " << check.nTriangles()
            << " triangles, " << check.nComponents() << " piece(s), volume "
            << check.volume() << ", " << clock.timeIncrement() << " s -> "
            << dir/file.name() << endl;
    }
    mkDir(dir);
    for (const word& name : names)
    {
        Foam::mv(staging/(name + ".stl"), dir/(name + ".stl"));
    }

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
