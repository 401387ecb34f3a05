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
    Foam::gradientCorrectionModels::bonetLok

Description
    Kernel-gradient renormalisation (Bonet & Lok 1999):
        L_i = M_i^-1,  M_i = sum_j V_j (r_j - r_i) (x) grad W_ij
    over the fluid and wall neighbours, so that the corrected gradient of
    a linear field is exact (on a lattice at h = 1.3 dx M_i is 0.974 I:
    the plain SPH gradient is 2.6 % short). Where M_i is near singular
    (a free surface, a splash) its eigenvalues are held at minEigenvalue
    or above: the correction amplifies grad W by at most 1/minEigenvalue.
    In 2D the empty direction is left alone (Eigen's 3x3 symmetric
    eigensolver).

        gradientCorrection
        {
            type            bonetLok;
            minEigenvalue   0.5;    // (0, 1]: a half-space's M is 0.5 I
        }

SourceFiles
    bonetLok.C

\*---------------------------------------------------------------------------*/

#ifndef gradientCorrectionModels_bonetLok_H
#define gradientCorrectionModels_bonetLok_H

#include "gradientCorrectionModel.H"

namespace Foam
{
namespace gradientCorrectionModels
{

class bonetLok
:
    public gradientCorrectionModel
{
    const scalar minEigenvalue_;

public:

    TypeName("bonetLok");

    explicit bonetLok(const dictionary& dict);

    //- M_i from the pairs (unit tests check it against a lattice)
    static void momentMatrix
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const bool walls,
        const scalar rho0,
        symmTensorField& M
    );

    //- M's inverse with its eigenvalues held at minEigenvalue or above
    //  (2D: the empty direction's row and column left as identity)
    static symmTensor guardedInverse
    (
        const symmTensor& M,
        const scalar minEigenvalue,
        const label emptyDir
    );

    virtual void correct
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const bool walls,
        const scalar rho0
    ) const;

    virtual void describe(Ostream& os) const;
};

} // End namespace gradientCorrectionModels
} // End namespace Foam

#endif
