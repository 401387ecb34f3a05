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
#include "writeCheck.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "OStringStream.H"
#include "stringList.H"
#include <cerrno>
#include <cstdio>
#include <cstring>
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

// What made a write fail: the errno of a failed call, else the writer's
// last errno if it is one a write fails with, else a full file system
// (under 1 MB free: what a cut-short file on it means)
string writeCause(const int checkErrno, const int writerErrno, const fileName& dir)
{
    int e = checkErrno;
    if (!e)
    {
        for (const int w : {ENOSPC, EDQUOT, EIO, EFBIG, EROFS})
        {
            if (writerErrno == w) e = w;
        }
    }
    if (!e)
    {
        const double avail = writeCheck::freeBytes(dir);
        if (avail >= 0 && avail < 1048576) e = ENOSPC;
    }
    return e ? string(std::strerror(e)) : string("cause unknown");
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
    active_(force || runTime.writeTime()),
    writerErrno_(0)
{
    if (active_)
    {
        const fileName staged(runTime_.path()/stagingName/runTime_.timeName());
        rmDir(staged, true);
        // A folder that cannot be made shows in commit()'s check, on every
        // processor at the same point
        mkDir(staged);
        // Time's own purge removes a staged copy of the oldest time: give
        // it one, empty, so that it finds what it looks for
        for (const word& t : committed)
        {
            mkDir(runTime_.path()/stagingName/t);
        }
        runTime_.caseName() = caseName_/stagingName;
        // The writer's streams leave their errno: start from none
        errno = 0;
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


void Foam::safeTimeWrite::fail
(
    const string& problem,
    const string& cause,
    const bool together
)
{
    // The file system as the write left it, then nothing of it kept
    const string fileSystem(writeCheck::fileSystem(runTime_.path()));
    rmDir(runTime_.path()/stagingName, true);
    active_ = false;
    word last("none");
    for (const instant& t : TimePaths::findTimes(runTime_.path()))
    {
        if (t.name() != "constant" && t.name() != runTime_.timeName()) last = t.name();
    }
    // Every processor here together: the master says what failed where
    // (a FatalError on all would race MPI_Abort and lose the text)
    stringList why(Pstream::nProcs());
    why[Pstream::myProcNo()] =
        problem.empty() ? string()
      : problem + " (" + cause + ")\n    on the file system " + fileSystem;
    if (together)
    {
        Pstream::gatherList(why);
        if (!Pstream::master())
        {
            // Ended by the master's exit
            string none;
            Pstream::scatter(none);
        }
    }
    OStringStream os;
    forAll(why, p)
    {
        if (why[p].empty()) continue;
        if (Pstream::parRun() && together) os << nl << "    processor" << p << ": ";
        os << why[p].c_str();
    }
    FatalErrorInFunction
        << "writing time " << runTime_.timeName() << " failed: "
        << os.str().c_str() << nl
        << "    Nothing of time " << runTime_.timeName() << " was kept; the"
        << " latest complete time in " << runTime_.path().c_str() << " is " << last
        << ". Free space and restart (startFrom latestTime)"
        << exit(FatalError);
}


bool Foam::safeTimeWrite::run(const std::function<bool()>& writer)
{
    // OpenFOAM's streams stop a write that fails mid-file (a full disk)
    // with a FatalIOError: caught here, so commit() can clean up and say why
    const bool ioThrows = FatalIOError.throwExceptions(true);
    const bool throws = FatalError.throwExceptions(true);
    bool ok = false;
    try
    {
        ok = writer();
    }
    catch (const Foam::error& e)
    {
        writerError_ = e.message();
        writerErrno_ = errno;
    }
    FatalIOError.throwExceptions(ioThrows);
    FatalError.throwExceptions(throws);
    return ok;
}


void Foam::safeTimeWrite::commit(const bool written)
{
    if (!active_) return;
    const int writerErrno = writerErrno_ ? writerErrno_ : errno;
    runTime_.caseName() = caseName_;
    const fileName stage(runTime_.path()/stagingName);
    const fileName staged(stage/runTime_.timeName());

    // A writer stopped part-way may have left the others in one of its
    // collective calls: this processor stops alone (its exit ends them,
    // before any of them can commit)
    if (!written && writerError_.size() && Pstream::parRun())
    {
        fail(writerError_, writeCause(0, writerErrno, runTime_.path()), false);
    }

    // Every file whole and on the disk before the rename; a time is
    // committed on every processor or on none
    int checkErrno = 0;
    const string problem
    (
        written
      ? writeCheck::check(staged, checkErrno)
      : writerError_.size() ? writerError_
      : string("the writer reported a stream error")
    );
    bool ok = problem.empty();
    if (Pstream::parRun()) reduce(ok, andOp<bool>());
    if (!ok)
    {
        fail
        (
            problem,
            problem.empty() ? string()
          : writeCause(checkErrno, writerErrno, runTime_.path()),
            true
        );
    }

    moveInto(staged, runTime_.timePath());
    rmDir(stage, true);
    // The renames reach the disk with the folders' entries (a merge
    // renames inside the time's folder)
    writeCheck::syncDir(runTime_.timePath());
    writeCheck::syncDir(runTime_.path());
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
    if (staged.active())
    {
        staged.commit(staged.run([&]{ write(); return true; }));
    }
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
