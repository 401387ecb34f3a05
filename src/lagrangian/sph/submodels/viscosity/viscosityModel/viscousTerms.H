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
    Foam::viscousTerms

Description
    The viscous pair terms a cloud selected, summed: each viscosity model's
    own term (artificialTerm, laminarTerm, monaghan2005Term, each in its
    model's folder) with the coefficients of every model of that kind
    added (the terms are linear in them). The pair-force pass evaluates
    the active ones with the pressure in one loop over the pairs, compiled
    for the terms present (sphPasses::pairForces).
    A new viscosity model is a folder with its model and its term, and
    its term's line in Terms below.

\*---------------------------------------------------------------------------*/

#ifndef viscousTerms_H
#define viscousTerms_H

#include "artificialTerm.H"
#include "laminarTerm.H"
#include "monaghan2005Term.H"
#include <tuple>

namespace Foam
{

struct viscousTerms
{
    //- Every term the pair pass can compile in, in the order it adds them
    using Terms = std::tuple<artificialTerm, laminarTerm, monaghan2005Term>;

    Terms terms;

    template<class Term> Term& get() { return std::get<Term>(terms); }
    template<class Term> const Term& get() const { return std::get<Term>(terms); }

    bool artificial() const { return get<artificialTerm>().active(); }

    //- The fluid's kinematic viscosity from the physical models: the step
    //  limit's and the no-slip walls'
    scalar nu() const { return get<laminarTerm>().nu + get<monaghan2005Term>().nu; }
    bool laminar() const { return nu() > 0; }

    //- The viscosity the explicit step limit is set by: monaghan2005's
    //  stencil is stiffer (at 0.125 h^2/nu it diverges in Poiseuille flow,
    //  at half that it runs), so it counts twice
    scalar nuStep() const
    {
        return get<laminarTerm>().nu + 2*get<monaghan2005Term>().nu;
    }

    //- A fluid particle's viscous term with a no-slip wall particle (p's
    //  j): each active term's own wall form
    vector wallTerm(const viscousPair& p) const
    {
        vector ai(Zero);
        std::apply
        (
            [&](const auto&... term)
            {
                ((term.active() ? term.addWall(p, ai) : void()), ...);
            },
            terms
        );
        return ai;
    }
};

} // End namespace Foam

#endif
