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
    Foam::densityDiffusionModel

Description
    Base class of the delta-SPH density diffusion added to the continuity
    equation (`density continuity` only), selected by

        densityDiffusion { type none|molteni|antuono|fourtakas; delta 0.1; }

    Every model adds, over fluid pairs,

        D_i = delta c0 sum_j h_ij V_j psi_ij . grad_i W_ij,
        psi_ij = 2 (rho_j - rho_i - rhoH_ji) x_ji/|x_ij|^2 - (G_i + G_j)

    and differs in two choices: G, a renormalised density gradient
    (antuono; zero otherwise), and rhoH, the hydrostatic density
    difference of the fluid's equation of state (fourtakas; zero
    otherwise), which stops the diffusion from flattening a column's
    hydrostatic density. Fourtakas et al. write it rho(rho0 g . x_ji) -
    rho0 per pair; here it is rhoH_j - rhoH_i with rhoH_i the density at
    the hydrostatic pressure below the fluid's highest point, equal to
    second order in p/B and one equation-of-state call a particle (the
    pair form's pow() per pair made a WCSPH step 3.8x slower). Walls take
    no part (as DualSPHysics).

SourceFiles
    densityDiffusionModel.C

\*---------------------------------------------------------------------------*/

#ifndef densityDiffusionModel_H
#define densityDiffusionModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "equationOfState.H"
#include "sphFluidState.H"

namespace Foam
{

class densityDiffusionModel
{
protected:

    //- The diffusion coefficient (0.1 in the references)
    const scalar delta_;

    //- The fluid's equation of state: c0, and rhoH for fourtakas
    autoPtr<equationOfState> eos_;

    //- Renormalised gradients G_i: sum_j V_j (rho_j - rho_i) L_i grad_i W_ij,
    //  L_i the inverse of sum_j V_j grad_i W_ij x_ji (antuono)
    void renormalisedGradient(const sphFluidState& s, vectorField& G) const;

    //- Add D_i with G (empty: zero) and, if asked, rhoH
    void addPairTerms
    (
        const sphFluidState& s,
        const vector& g,
        const vectorField& G,
        const bool hydrostatic,
        scalarField& drhodt
    ) const;

public:

    TypeName("densityDiffusionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        densityDiffusionModel,
        dictionary,
        (const dictionary& dict, const dictionary& eosDict),
        (dict, eosDict)
    );

    densityDiffusionModel(const dictionary& dict, const dictionary& eosDict);

    //- `type none` when the dictionary is empty or absent
    static autoPtr<densityDiffusionModel> New
    (
        const dictionary& dict,
        const dictionary& cloudDict
    );

    virtual ~densityDiffusionModel() = default;

    //- False for `none`
    virtual bool active() const { return true; }

    //- Add the diffusion to the continuity equation's rate
    virtual void addRate
    (
        const sphFluidState& s,
        const vector& g,
        scalarField& drhodt
    ) const = 0;
};

} // End namespace Foam

#endif
