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
    Foam::densityDiffusionModels::none

Description
    No density diffusion (the default): inactive, costs nothing.

SourceFiles
    noDensityDiffusion.C

\*---------------------------------------------------------------------------*/

#ifndef densityDiffusionModels_none_H
#define densityDiffusionModels_none_H

#include "densityDiffusionModel.H"

namespace Foam
{
namespace densityDiffusionModels
{

class none
:
    public densityDiffusionModel
{
public:

    TypeName("none");

    none(const dictionary& dict, const equationOfState& eos)
    :
        densityDiffusionModel(dict, eos)
    {}

    virtual bool active() const { return false; }

    virtual void addRate
    (
        const sphFluidState& s,
        const vector& g,
        scalarField& drhodt
    ) const
    {}
};

} // End namespace densityDiffusionModels
} // End namespace Foam

#endif
