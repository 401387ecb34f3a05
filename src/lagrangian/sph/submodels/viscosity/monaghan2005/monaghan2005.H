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
    Foam::viscosityModels::monaghan2005

Description
    Laminar (Newtonian) viscosity in Monaghan's (2005) momentum-conserving
    form: `{ type monaghan2005; nu 1e-6; }`. Its pair term is
    monaghan2005Term.H: a central force, so angular momentum is conserved
    (laminar's Morris form is not). Where the fluid compresses its
    continuum limit adds a bulk-viscous term to nu lap v; on a lattice it
    wants h of 2 dx or more (monaghan2005Term.H).

SourceFiles
    monaghan2005.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_monaghan2005_H
#define viscosityModels_monaghan2005_H

#include "kinematicViscosity.H"

namespace Foam
{
namespace viscosityModels
{

class monaghan2005
:
    public kinematicViscosity
{
public:

    TypeName("monaghan2005");

    explicit monaghan2005(const dictionary& dict);

    virtual void addTerm(viscousTerms& terms) const;
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
