#include "safeTimeWrite.H"
#include "OSspecific.H"
#include <cstdio>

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
}


void Foam::safeTimeWrite::discardUnfinished(const fileName& casePath)
{
    const fileName stage(casePath/stagingName);
    if (isDir(stage))
    {
        WarningInFunction
            << "an unfinished write was found (the run was killed while"
            << " writing time " << readDir(stage, fileName::DIRECTORY)
            << "): discarded; the time directories in the case are complete"
            << endl;
        rmDir(stage, true);
    }
}
