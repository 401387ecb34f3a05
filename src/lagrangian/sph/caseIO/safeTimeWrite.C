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

#include "safeTimeWrite.H"
#include "OSspecific.H"
#include <cstdio>
#include <deque>

const Foam::word Foam::safeTimeWrite::stagingName(".sphWrite");

namespace
{

using namespace Foam;

void renameOrFail(const fileName& src, const fileName& dst)
{
    if (std::rename(src.c_str(), dst.c_str()) != 0)
    {
        FatalErrorInFunction
            << "cannot move " << src << " to " << dst
            << ": the staged write stays in " << src << exit(FatalError);
    }
}

// Move src into dst: new entries and files by one rename each; existing
// folders merged, but a cloud's folder (under lagrangian) replaced whole
void moveInto(const fileName& src, const fileName& dst)
{
    if (!exists(dst, false, false))
    {
        renameOrFail(src, dst);
    }
    else if (isDir(src) && isDir(dst) && dst.path().name() != "lagrangian")
    {
        for (const fileName::Type t : {fileName::FILE, fileName::DIRECTORY, fileName::LINK})
        {
            for (const fileName& e : readDir(src, t, false, false))
            {
                moveInto(src/e, dst/e);
            }
        }
    }
    else if (isDir(src))
    {
        const fileName old(dst + ".sphOld");
        rmDir(old, true);
        renameOrFail(dst, old);
        renameOrFail(src, dst);
        rmDir(old, true);
    }
    else
    {
        renameOrFail(src, dst);
    }
}

// The times this run committed, oldest first, for purgeWrite: Time purges
// inside the staging folder (its case name is redirected), so the purge of
// the case's own times is done here, after each commit
std::deque<word> committed;

} // End anonymous namespace


Foam::safeTimeWrite::safeTimeWrite(Time& runTime, const bool force)
:
    runTime_(runTime),
    caseName_(runTime.caseName()),
    active_(force || runTime.writeTime())
{
    if (active_)
    {
        const fileName staged(runTime_.path()/stagingName/runTime_.timeName());
        rmDir(staged, true);
        mkDir(staged);
        // Time's own purge removes a staged copy of the oldest time: give
        // it one, empty, so that it finds what it looks for
        for (const word& t : committed)
        {
            mkDir(runTime_.path()/stagingName/t);
        }
        runTime_.caseName() = caseName_/stagingName;
    }
}


Foam::safeTimeWrite::~safeTimeWrite()
{
    if (active_)
    {
        runTime_.caseName() = caseName_;
        rmDir(runTime_.path()/stagingName, true);
    }
}


void Foam::safeTimeWrite::commit()
{
    if (!active_) return;
    runTime_.caseName() = caseName_;
    const fileName stage(runTime_.path()/stagingName);
    moveInto(stage/runTime_.timeName(), runTime_.timePath());
    rmDir(stage, true);
    active_ = false;

    const label purge =
        runTime_.controlDict().getOrDefault<label>("purgeWrite", 0);
    if (purge > 0)
    {
        if (committed.empty() || committed.back() != runTime_.timeName())
        {
            committed.push_back(runTime_.timeName());
        }
        while (label(committed.size()) > purge)
        {
            rmDir(runTime_.path()/committed.front(), true);
            committed.pop_front();
        }
    }
}


void Foam::safeTimeWrite::write
(
    Time& runTime,
    const std::function<void()>& write,
    const bool force
)
{
    safeTimeWrite staged(runTime, force);
    write();
    staged.commit();
}


void Foam::safeTimeWrite::discardUnfinished(const fileName& casePath)
{
    const fileName stage(casePath/stagingName);
    if (isDir(stage))
    {
        // The staged time: the folder with something in it (purgeWrite's
        // stand-ins are empty)
        fileName staged("?");
        for (const fileName& t : readDir(stage, fileName::DIRECTORY))
        {
            if (readDir(stage/t, fileName::DIRECTORY).size() || readDir(stage/t).size()) staged = t;
        }
        WarningInFunction
            << "an unfinished write was found (the run was killed while"
            << " writing time " << staged
            << "): discarded; the time directories in the case are complete"
            << endl;
        rmDir(stage, true);
    }
}
