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
    Foam::viscosityModels::laminar

Description
    Laminar (Newtonian) viscosity in the form of Morris, Fox & Zhu (1997):
    `{ type laminar; nu 1e-6; }`. Its pair term is laminarTerm.H (the
    kernel's first derivative only; not angular-momentum conserving).

SourceFiles
    laminar.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_laminar_H
#define viscosityModels_laminar_H

#include "kinematicViscosity.H"

namespace Foam
{
namespace viscosityModels
{

class laminar
:
    public kinematicViscosity
{
public:

    TypeName("laminar");

    explicit laminar(const dictionary& dict);

    virtual void addTerm(viscousTerms& terms) const;
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
