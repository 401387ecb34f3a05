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
    Foam::cloudFunction

Description
    What a run reports or writes beside the physics, one object per entry
    of the cloud's `cloudFunctions` (OpenFOAM's CloudFunctionObject): it
    sees the cloud after every step, writes at write times inside the
    staged write, and prints its summary at the end. The entry's name is
    its type unless it gives `type`.

SourceFiles
    cloudFunction.C

\*---------------------------------------------------------------------------*/

#ifndef cloudFunction_H
#define cloudFunction_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class sphCloud;
class pressureSolver;

class cloudFunction
{
protected:

    const sphCloud& cloud_;

public:

    TypeName("cloudFunction");

    declareRunTimeSelectionTable
    (
        autoPtr,
        cloudFunction,
        dictionary,
        (const dictionary& dict, const sphCloud& cloud),
        (dict, cloud)
    );

    cloudFunction(const dictionary&, const sphCloud& cloud) : cloud_(cloud) {}

    //- The function of entry name, dict (type: the name by default)
    static autoPtr<cloudFunction> New
    (
        const word& name,
        const dictionary& dict,
        const sphCloud& cloud
    );

    virtual ~cloudFunction() = default;

    //- The inputs are checked and the time loop begins: files may be
    //  opened (a run refused for bad input leaves the case as it was)
    virtual void open() {}

    //- After each step of the solver
    virtual void postStep(const pressureSolver&) {}

    //- At a write time, inside the staged write of the time directory
    virtual void write() const {}

    //- The end of the run
    virtual void summary(const pressureSolver&) const {}
};

} // End namespace Foam

#endif
