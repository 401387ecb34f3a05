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
    Foam::densityDiffusionModels::deltaSPH

Description
    The delta-SPH density diffusion, one term with two choices
    (densityDiffusionModel.H), selected under three names:

        molteni     Molteni & Colagrossi 2009: the Laplacian of the density.
                    It smooths a column's hydrostatic density too, so a
                    column sags (Antuono et al. 2010)
        antuono     Antuono et al. 2010: less the renormalised density
                    gradients, so it vanishes for a linear density field
                    (one extra pass over the pairs)
        fourtakas   Fourtakas et al. 2019: on the density less the
                    equation of state's hydrostatic density, so a column
                    keeps its density without the gradient pass

SourceFiles
    deltaSPHs.C

\*---------------------------------------------------------------------------*/

#ifndef densityDiffusionModels_deltaSPH_H
#define densityDiffusionModels_deltaSPH_H

#include "densityDiffusionModel.H"

namespace Foam
{
namespace densityDiffusionModels
{

template<bool Renormalised, bool Hydrostatic>
class deltaSPH
:
    public densityDiffusionModel
{
public:

    TypeName("deltaSPH");

    deltaSPH(const dictionary& dict, const equationOfState& eos)
    :
        densityDiffusionModel(dict, eos)
    {}

    virtual void addRate
    (
        const sphFluidState& s,
        const vector& g,
        scalarField& drhodt
    ) const
    {
        vectorField G;
        if (Renormalised) renormalisedGradient(s, G);
        addPairTerms(s, g, G, Hydrostatic, drhodt);
    }
};

typedef deltaSPH<false, false> molteni;
typedef deltaSPH<true, false> antuono;
typedef deltaSPH<false, true> fourtakas;

} // End namespace densityDiffusionModels
} // End namespace Foam

#endif
