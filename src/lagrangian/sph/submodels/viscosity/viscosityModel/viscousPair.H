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
    Foam::viscousPair

Description
    What a viscous pair term sees of a fluid pair (i, j) in the pair-force
    pass: r_ij, |r_ij|^2, h_ij, v_ij, (dW/dr)/r of the pair, the densities
    and m_j. A term adds to f, the factor of -m_j grad W_ij it shares with
    the pressure (a force along r_ij), or to a_i directly.

\*---------------------------------------------------------------------------*/

#ifndef viscousPair_H
#define viscousPair_H

#include "vector.H"

namespace Foam
{

struct viscousPair
{
    vector rij;
    scalar r2;
    scalar hij;
    vector vij;
    scalar gradW;
    scalar rhoI, rhoJ;
    scalar invRhoI, invRhoJ;
    scalar mj;

    //- The artificial viscosity's sound speed, and 2 or 3
    scalar c0;
    label nDim;
};

} // End namespace Foam

#endif
