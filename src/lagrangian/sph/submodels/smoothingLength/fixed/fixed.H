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
    Foam::smoothingLengthModels::fixed

Description
    Constant smoothing length: each particle keeps the h it was seeded
    with, or all take `h` when the dictionary gives one.

SourceFiles
    fixed.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingLengthModels_fixed_H
#define smoothingLengthModels_fixed_H

#include "smoothingLengthModel.H"

namespace Foam
{
namespace smoothingLengthModels
{

class fixed
:
    public smoothingLengthModel
{
    //- Given h, or 0 to keep the particles' own
    const scalar h_;

public:

    TypeName("fixed");

    explicit fixed(const dictionary& dict);

    virtual void initialise(sphFluidState& s);

    virtual bool correct(sphFluidState&, const sphKernelTable&, const densityFunction&)
    {
        return false;
    }
};

} // End namespace smoothingLengthModels
} // End namespace Foam

#endif
