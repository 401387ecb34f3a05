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
    equation (`density continuity` only; walls take no part, as
    DualSPHysics), over fluid pairs:
        D_i = delta c0 sum_j h_ij V_j psi_ij . grad_i W_ij,
        psi_ij = 2 (rho_j - rho_i - rhoH_ji) x_ji/|x_ij|^2 - (G_i + G_j)
    G a renormalised density gradient (antuono; else zero), rhoH the
    equation of state's hydrostatic density difference (fourtakas; else
    zero), which keeps a column's hydrostatic density. Fourtakas et al.
    write it per pair, rho(rho0 g . x_ji) - rho0; here rhoH_j - rhoH_i,
    rhoH_i the density at the hydrostatic pressure below the fluid's top:
    equal to second order in p/B, one equation-of-state call a particle
    instead of a pow() per pair.

        densityDiffusion { type none; delta 0.1; }
                            // none molteni antuono fourtakas (deltaSPH.H)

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
    //- The solver's equation of state (rho0, c0, the hydrostatic density)
    const equationOfState& eos_;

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
        (const dictionary& dict, const equationOfState& eos),
        (dict, eos)
    );

    densityDiffusionModel(const dictionary& dict, const equationOfState& eos);

    //- `type none` when the dictionary is empty or absent
    static autoPtr<densityDiffusionModel> New
    (
        const dictionary& dict,
        const equationOfState& eos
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
