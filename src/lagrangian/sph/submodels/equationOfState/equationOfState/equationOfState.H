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
    Foam::equationOfState

Description
    Base class of the weakly compressible equations of state p(rho),
    selected by `equationOfState { type <name>; rho0 ..; }`.
    `clampNegativePressure` (default yes) removes the tensile pull that a
    summation density gives at a free surface, as graphics WCSPH codes do.

SourceFiles
    equationOfState.C

\*---------------------------------------------------------------------------*/

#ifndef equationOfState_H
#define equationOfState_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "scalarField.H"

namespace Foam
{

class equationOfState
{
protected:

    const scalar rho0_;
    const bool clampNegative_;

public:

    TypeName("equationOfState");

    declareRunTimeSelectionTable
    (
        autoPtr,
        equationOfState,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit equationOfState(const dictionary& dict);

    static autoPtr<equationOfState> New(const dictionary& dict);

    virtual ~equationOfState() = default;

    //- Reference density
    scalar rho0() const { return rho0_; }

    //- Pressure at density rho, before clamping
    virtual scalar pressure(const scalar rho) const = 0;

    //- Density at pressure p (the inverse of pressure)
    virtual scalar density(const scalar p) const = 0;

    //- Reference sound speed (time step and artificial viscosity)
    virtual scalar c0() const = 0;

    //- Pressures of all particles, clamped if asked
    void correct(const scalarField& rho, scalarField& p) const;
};

} // End namespace Foam

#endif
