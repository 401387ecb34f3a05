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
    Foam::viscosityModels::none

Description
    No viscosity: inactive, so the cloud drops it and never loops for it.

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_none_H
#define viscosityModels_none_H

#include "viscosityModel.H"

namespace Foam
{
namespace viscosityModels
{

class none
:
    public viscosityModel
{
public:

    TypeName("none");

    explicit none(const dictionary& dict) : viscosityModel(dict) {}

    virtual bool active() const { return false; }

    virtual void addTerm(viscousTerms&) const {}
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
