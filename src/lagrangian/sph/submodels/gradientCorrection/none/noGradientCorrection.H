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
    Foam::gradientCorrectionModels::none

Description
    No kernel-gradient correction (the default): s.L stays empty and the
    pair pass takes grad W as the kernel gives it.

SourceFiles
    noGradientCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef gradientCorrectionModels_none_H
#define gradientCorrectionModels_none_H

#include "gradientCorrectionModel.H"

namespace Foam
{
namespace gradientCorrectionModels
{

class none
:
    public gradientCorrectionModel
{
public:

    TypeName("none");

    explicit none(const dictionary& dict) : gradientCorrectionModel(dict) {}

    virtual bool active() const { return false; }

    virtual void correct
    (
        sphFluidState& s, const sphKernelTable&, const bool, const scalar
    ) const
    {
        s.L.clear();
    }
};

} // End namespace gradientCorrectionModels
} // End namespace Foam

#endif
