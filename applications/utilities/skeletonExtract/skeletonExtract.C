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
    skeletonExtract

Description
    Extracts the skeletons named in system/skeletonDict and writes each as
    VTK polydata (graph and contours) under
        postProcessing/skeleton/<time>/<name>_graph.vtk, <name>_contours.vtk
    for ParaView, next to foamToVTK's output. <time> is the start time, or
    each key frame's time for a key-frame target. Prints the node, edge and
    loop counts and the seconds each took (extraction, and reading and
    checking the surface apart). Every skeleton is extracted before any is
    written, so a bad entry leaves no output behind; entries on the same
    surface read it once.

        reeb   { type reebGraph;      surface shape.stl; levels 16; }
        simple { type levelCentroids; surface shape.stl; levels 16; }
        frames { type reebGraph; levels 16; frames ({time 0; surface a.stl;}); }

Usage
    skeletonExtract [-dict <file>]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "keywords.H"
#include "inputScan.H"
#include "Time.H"
#include "IOdictionary.H"
#include "cpuTime.H"
#include "clockTime.H"
#include "skeletonModel.H"
#include "skeletonSequence.H"
#include "skeletonVtkWriter.H"
#include <vector>

using namespace Foam;

//- One line per skeleton; readSeconds < 0: not timed apart (key frames)
void report(const word& name, const skeleton& s, const scalar readSeconds, const scalar seconds)
{
    Info<< "    " << name << " (" << s.model() << "): "
        << s.size() << " nodes, " << s.edges().size() << " edges, "
        << s.nLoops() << " loops, " << s.nComponents() << " components; "
        << s.count(skeleton::nodeType::end) << " end, "
        << s.count(skeleton::nodeType::split) << " split, "
        << s.count(skeleton::nodeType::merge) << " merge; "
        << seconds << " s";
    if (readSeconds >= 0)
    {
        Info<< " (reading the surface " << readSeconds << " s)";
    }
    Info<< endl;
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption("dict", "file", "Skeleton dictionary (default system/skeletonDict)");
    #include "setRootCase.H"
    #include "createTime.H"

    const fileName dictFile = args.getOrDefault<fileName>("dict", "system/skeletonDict");
    const fileName dictPath =
        dictFile.isAbsolute() ? dictFile : runTime.path()/dictFile;
    inputScan::file(dictPath);
    IOdictionary skeletonDict
    (
        IOobject
        (
            dictFile.name(),
            dictFile.path().isAbsolute() ? dictFile.path() : runTime.path()/dictFile.path(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    const fileName surfaceDir = runTime.path()/runTime.constant()/"triSurface";
    const fileName outDir = runTime.path()/"postProcessing"/"skeleton";

    if (skeletonDict.toc().empty())
    {
        FatalIOErrorInFunction(skeletonDict)
            << "no skeletons: give one sub-dictionary per skeleton, e.g."
            << " reeb { type reebGraph; surface shape.stl; levels 16; }"
            << exit(FatalIOError);
    }

    // Every skeleton is extracted before any is written: a bad entry
    // leaves no output from the ones before it
    PtrList<skeletonModel> models;
    std::vector<skeleton> skeletons;
    DynamicList<fileName> dirs;
    for (const entry& e : skeletonDict)
    {
        // Each entry is a skeleton (a value here is refused as one)
        const dictionary& dict = keywords::subDict(skeletonDict, e.keyword());
        const word& name = e.keyword();
        clockTime clock;
        if (keywords::found(dict, "frames"))
        {
            const skeletonSequence seq(dict, surfaceDir);
            const scalar seconds = clock.timeIncrement();
            for (label i = 0; i < seq.size(); ++i)
            {
                // Each frame's share of reading and extracting them all
                report(name + " frame " + Foam::name(i), seq.frame(i), -1, seconds/seq.size());
                skeletons.push_back(seq.frame(i));
                dirs.append(outDir/Time::timeName(seq.time(i))/name);
            }
        }
        else
        {
            models.append(skeletonModel::New(dict, surfaceDir));
            const scalar readSeconds = clock.timeIncrement();
            skeletons.push_back(models.last().extract());
            report(name, skeletons.back(), readSeconds, clock.timeIncrement());
            dirs.append(outDir/runTime.timeName()/name);
        }
    }
    keywords::check(skeletonDict);
    for (size_t k = 0; k < skeletons.size(); ++k)
    {
        for (const fileName& f : skeletonVtkWriter::write(skeletons[k], dirs[k]))
        {
            Info<< "    wrote " << f << endl;
        }
    }

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
