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
    Foam::safeTimeWrite

Description
    Crash-safe writing of a time directory: while in scope, everything the
    case writes goes to the staging folder <case>/.sphWrite/<time> (Time's
    case name redirected, as processor cases do); commit() checks every
    staged file (writeCheck) and moves it into place with rename(2), so a
    time directory is complete or absent whatever instant the process is
    killed at. An existing time (sphInit's 0, sphDensity's start) is merged
    entry by entry, a cloud's folder replaced whole. A failed write removes
    the staged files and stops with a FatalError naming the time, the cause
    and the file system. In parallel a time is renamed on every processor
    or on none (one whose write failed stops alone; the others, waiting for
    it, cannot commit). purgeWrite is done here, after each commit.

SourceFiles
    safeTimeWrite.C

\*---------------------------------------------------------------------------*/

#ifndef safeTimeWrite_H
#define safeTimeWrite_H

#include "Time.H"
#include <functional>

namespace Foam
{

class safeTimeWrite
{
    Time& runTime_;

    //- The case name while not staging
    const fileName caseName_;

    //- Staging is on (a write time, or forced)
    bool active_;

    //- A writer's error (a FatalIOError of its streams) and its errno
    string writerError_;
    int writerErrno_;

    //- Remove the staged files and stop: this processor's problem (empty:
    //  none) and its cause; together: every processor is here (in
    //  parallel the master then reports them all)
    void fail(const string& problem, const string& cause, const bool together);

public:

    //- The staging folder's name inside the case
    static const word stagingName;

    //- Stage when the time is a write time (or always, with force)
    explicit safeTimeWrite(Time& runTime, const bool force = false);

    safeTimeWrite(const safeTimeWrite&) = delete;
    void operator=(const safeTimeWrite&) = delete;

    //- Restores the case name; without commit() the staged files are
    //  removed (a failed write leaves nothing behind)
    ~safeTimeWrite();

    bool active() const { return active_; }

    //- Run a writer (returning what Time::write returns) with OpenFOAM's
    //  stream errors caught: false when it failed, its message kept for
    //  commit()
    bool run(const std::function<bool()>& writer);

    //- Check what was staged and move it into the case (restoring the
    //  case name); written: what the writer returned (false: a stream
    //  failed). A failed check is a FatalError
    void commit(const bool written);

    //- Run write() staged (at a write time, or always with force) and
    //  commit what it wrote
    static void write
    (
        Time& runTime,
        const std::function<void()>& write,
        const bool force = false
    );

    //- Remove a staging folder left by a killed run, with a warning
    static void discardUnfinished(const fileName& casePath);
};

} // End namespace Foam

#endif
