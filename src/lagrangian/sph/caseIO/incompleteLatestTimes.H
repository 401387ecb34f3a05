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
    Foam::incompleteLatestTimes

Description
    startFrom latestTime continues from the latest time that is complete
    (timeCompleteness) on every processor. The later times are found
    before the Time is built (reading only), held out of the Time's way
    while it picks its start (hide(): renamed <time>.incomplete, then
    restore()), and moved aside for good (moveAside(), with a warning
    naming what each lacks and where) only once the run's inputs are
    checked: a run that stops on bad input leaves the case as it was (an
    exit while they are hidden puts them back).

    In parallel the times of every processor are looked at together: a
    time one processor committed while another was still staging it (a
    kill between the two renames) is set aside on all of them, so every
    processor starts at the same time.

SourceFiles
    incompleteLatestTimes.C

\*---------------------------------------------------------------------------*/

#ifndef incompleteLatestTimes_H
#define incompleteLatestTimes_H

#include "fileName.H"
#include "wordList.H"
#include "stringList.H"

namespace Foam
{

class incompleteLatestTimes
{
    //- This processor's case folder
    const fileName casePath_;

    //- The time the run will start from
    word start_;

    //- The times after it (on any processor), latest first, with what
    //  each lacks (the master's text covers every processor)
    wordList names_;
    stringList why_;

    //- Where each is while set aside here (empty: not on this processor)
    List<fileName> aside_;

    bool hidden_;

    void rename(const bool out);

public:

    //- Decide (reads only; in parallel every processor takes part)
    incompleteLatestTimes(const fileName& casePath, const word& cloudName);

    incompleteLatestTimes(const incompleteLatestTimes&) = delete;
    void operator=(const incompleteLatestTimes&) = delete;

    //- Puts hidden times back
    ~incompleteLatestTimes();

    bool empty() const { return names_.empty(); }

    //- Out of the Time's way while it picks the start
    void hide();

    //- Back in place (the Time has its start)
    void restore();

    //- Aside for good, with a warning for each
    void moveAside();
};

} // End namespace Foam

#endif
