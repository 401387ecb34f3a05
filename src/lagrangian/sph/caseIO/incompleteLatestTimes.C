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

#include "incompleteLatestTimes.H"
#include "timeCompleteness.H"
#include "TimePaths.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "HashTable.H"
#include "OStringStream.H"
#include <cstdlib>

namespace
{

using namespace Foam;

// The hidden times, put back by an exit (a FatalError) before restore()
incompleteLatestTimes* hiddenTimes = nullptr;

void restoreAtExit()
{
    if (hiddenTimes) hiddenTimes->restore();
}

string joined(const wordList& words)
{
    OStringStream os;
    forAll(words, i) os << (i ? ", " : "") << words[i].c_str();
    return os.str();
}

} // End anonymous namespace


Foam::incompleteLatestTimes::incompleteLatestTimes
(
    const fileName& casePath,
    const word& cloudName
)
:
    casePath_(casePath),
    hidden_(false)
{
    // Every processor's times, so that all look at the same list
    List<wordList> procNames(Pstream::nProcs());
    DynamicList<word> local;
    for (const instant& t : TimePaths::findTimes(casePath_))
    {
        if (t.name() != "constant") local.append(t.name());
    }
    procNames[Pstream::myProcNo()] = local;
    Pstream::gatherList(procNames);
    Pstream::scatterList(procNames);
    HashTable<scalar, word> values;
    for (const wordList& names : procNames)
    {
        for (const word& n : names) values.set(n, readScalar(n));
    }
    instantList times(values.size());
    label k = 0;
    forAllConstIters(values, iter) times[k++] = instant(iter.val(), iter.key());
    Foam::sort(times);

    DynamicList<word> names;
    DynamicList<string> why;
    // Keep the first time: with nothing complete to fall back on, the
    // start-time check says what is wrong
    label i = times.size() - 1;
    for (; i > 0; --i)
    {
        const word& name = times[i].name();
        const bool here = isDir(casePath_/name);
        const wordList bad
        (
            here ? timeCompleteness::problems(casePath_, name, cloudName, false)
          : wordList({"absent"})
        );
        bool complete = bad.empty();
        reduce(complete, andOp<bool>());
        if (complete) break;

        stringList procWhy(Pstream::nProcs());
        procWhy[Pstream::myProcNo()] = bad.empty() ? string("complete") : joined(bad);
        Pstream::gatherList(procWhy);
        string text(procWhy[0]);
        if (Pstream::parRun())
        {
            OStringStream os;
            forAll(procWhy, p) os << (p ? "; " : "") << "processor" << p << ": " << procWhy[p].c_str();
            text = os.str();
        }
        names.append(name);
        why.append(text);
    }
    start_ = times.size() ? times[max(i, 0)].name() : word("none");
    names_ = std::move(names);
    why_ = std::move(why);
    aside_.setSize(names_.size());
}


Foam::incompleteLatestTimes::~incompleteLatestTimes()
{
    restore();
}


void Foam::incompleteLatestTimes::rename(const bool out)
{
    forAll(names_, i)
    {
        const fileName here(casePath_/names_[i]);
        if (out && isDir(here))
        {
            fileName aside(here + ".incomplete");
            for (label k = 1; exists(aside, false, false); ++k)
            {
                aside = here + ".incomplete" + Foam::name(k);
            }
            aside_[i] = aside;
            Foam::mv(here, aside);
        }
        else if (!out && aside_[i].size())
        {
            Foam::mv(aside_[i], here);
            aside_[i].clear();
        }
    }
}


void Foam::incompleteLatestTimes::hide()
{
    if (hidden_ || empty()) return;
    static bool registered = false;
    if (!registered)
    {
        std::atexit(restoreAtExit);
        registered = true;
    }
    rename(true);
    hidden_ = true;
    hiddenTimes = this;
}


void Foam::incompleteLatestTimes::restore()
{
    if (!hidden_) return;
    rename(false);
    hidden_ = false;
    hiddenTimes = nullptr;
}


void Foam::incompleteLatestTimes::moveAside()
{
    restore();
    rename(true);
    forAll(names_, i)
    {
        WarningInFunction
            << "time " << names_[i] << " is incomplete (" << why_[i].c_str()
            << "): moved to "
            << (aside_[i].size() ? aside_[i].name() : names_[i] + ".incomplete").c_str()
            << (Pstream::parRun() ? " on the processors that have it" : "")
            << "; a restart from the latest time continues from " << start_
            << endl;
    }
    // Set aside for good: nothing to put back
    forAll(aside_, i) aside_[i].clear();
}
