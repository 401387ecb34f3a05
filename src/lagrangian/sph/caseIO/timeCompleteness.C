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

#include "timeCompleteness.H"
#include "writeCheck.H"
#include "Time.H"
#include "OSspecific.H"
#include "cloud.H"
#include "sphParticle.H"

namespace
{

using namespace Foam;

// The files a restart reads from lagrangian/<cloud>: the particle's own
// and sphParticle's fields
wordList cloudFiles()
{
    // The barycentric coordinates (a Cloud reads them, not the positions
    // sphInit and sphFoam write as well, which decomposePar does not)
    wordList files({"coordinates", "origId", "origProcId"});
    files.append(sphParticle::fieldNames());
    return files;
}

void checkFiles(const fileName& dir, const fileName& rel, DynamicList<word>& bad)
{
    for (const fileName& f : readDir(dir/rel, fileName::FILE, false, false))
    {
        if (!writeCheck::finished(dir/rel/f)) bad.append("truncated " + rel/f);
    }
    for (const fileName& d : readDir(dir/rel, fileName::DIRECTORY, false, false))
    {
        checkFiles(dir, rel/d, bad);
    }
}

} // End anonymous namespace


Foam::wordList Foam::timeCompleteness::problems
(
    const fileName& casePath,
    const word& timeName,
    const word& cloudName,
    const bool firstTime
)
{
    const fileName dir(casePath/timeName);
    DynamicList<word> bad;
    const fileName cloudDir(fileName(cloud::prefix)/cloudName);
    // A processor of a parallel run may own no particles: no cloud there
    if (!Pstream::parRun() || isDir(dir/cloudDir))
    {
        for (const word& f : cloudFiles())
        {
            if (!isFile(dir/cloudDir/f)) bad.append("missing " + cloudDir/f);
        }

    }
    if (!firstTime && !isFile(dir/"uniform"/"time"))
    {
        bad.append("missing uniform/time");
    }
    // What OpenFOAM writes and a restart reads: not a user's own files
    checkFiles(dir, cloud::prefix, bad);
    checkFiles(dir, "uniform", bad);
    return wordList(std::move(bad));
}


void Foam::timeCompleteness::checkStart
(
    const Time& runTime,
    const word& cloudName
)
{
    // The case's first time (sphInit's) has no time dictionary
    bool first = true;
    for (const instant& t : runTime.times())
    {
        if (t.name() == "constant") continue;
        first = t.name() == runTime.timeName();
        break;
    }
    const wordList bad
    (
        problems(runTime.path(), runTime.timeName(), cloudName, first)
    );
    if (bad.size())
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "the start time " << runTime.timeName() << " of cloud "
            << cloudName << " is incomplete: " << bad << nl
            << (
                   first
                 ? "    Seed it with sphInit"
                 : "    Restart from a complete time (startFrom latestTime"
                   " skips incomplete latest times); do not re-seed"
               )
            << exit(FatalIOError);
    }
}
