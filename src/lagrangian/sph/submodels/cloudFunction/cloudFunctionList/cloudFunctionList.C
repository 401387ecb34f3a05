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

#include "cloudFunctionList.H"
#include "sphCloud.H"
#include "keywords.H"

Foam::cloudFunctionList::cloudFunctionList(const sphCloud& cloud)
{
    const dictionary& cloudDict = cloud.dict();
    // The keywords they replaced (a case written for them would lose the
    // setting without a word)
    keywords::refuseMoved
    (
        cloudDict, "probes", "cloudFunctions { probes { fields ..; probeLocations ..; } }"
    );
    keywords::refuseMoved
    (
        cloudDict, "eulerianOutput", "cloudFunctions { eulerianFields {} } (listed: on)"
    );
    keywords::refuseMoved
    (
        cloudDict, "writeWalls", "cloudFunctions { wallParticles { enabled false; } } (default on)"
    );

    const dictionary& dict = keywords::optionalDict(cloudDict, "cloudFunctions");

    // The defaults first, in this order (their summaries print in it),
    // then the entries the case adds
    wordList names({"progress", "regime", "wallParticles", "controlParticles"});
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << e.keyword() << ": a cloud function is a dictionary,"
                << " e.g. " << e.keyword() << " {}" << exit(FatalIOError);
        }
        if (!names.found(e.keyword())) names.append(e.keyword());
    }

    const dictionary none;
    for (const word& name : names)
    {
        const dictionary* given = keywords::findDict(dict, name);
        const dictionary& entryDict = given ? *given : none;
        // Made even when switched off: a misspelt name or keyword in it is
        // refused, not ignored with it
        autoPtr<cloudFunction> f(cloudFunction::New(name, entryDict, cloud));
        if (!given || keywords::getOrDefault<bool>(*given, "enabled", true))
        {
            append(f.ptr());
        }
    }
}


void Foam::cloudFunctionList::open()
{
    for (cloudFunction& f : *this) f.open();
}


void Foam::cloudFunctionList::postStep(const pressureSolver& solver)
{
    for (cloudFunction& f : *this) f.postStep(solver);
}


void Foam::cloudFunctionList::write() const
{
    for (const cloudFunction& f : *this) f.write();
}


void Foam::cloudFunctionList::summary(const pressureSolver& solver) const
{
    for (const cloudFunction& f : *this) f.summary(solver);
}
