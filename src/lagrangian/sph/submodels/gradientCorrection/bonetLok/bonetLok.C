/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

// Eigen before OpenFOAM's headers: neither then sees the other's macros
#include <Eigen/Dense>

#include "bonetLok.H"
#include "addToRunTimeSelectionTable.H"
#include "keywords.H"
#include "boundaryModel.H"

namespace Foam
{
namespace gradientCorrectionModels
{
    defineTypeNameAndDebug(bonetLok, 0);
    addToRunTimeSelectionTable(gradientCorrectionModel, bonetLok, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gradientCorrectionModels::bonetLok::bonetLok(const dictionary& dict)
:
    gradientCorrectionModel(dict),
    minEigenvalue_(keywords::getOrDefault<scalar>(dict, "minEigenvalue", 0.5))
{
    if (!(minEigenvalue_ > 0 && minEigenvalue_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "minEigenvalue " << minEigenvalue_ << " must be in (0, 1]"
            << " (default 0.5: where the moment matrix is nearer singular"
            << " than a half-space's, its eigenvalues are held there; 1:"
            << " only a particle with a full kernel is corrected)"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::gradientCorrectionModels::bonetLok::momentMatrix
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const bool walls,
    const scalar rho0,
    symmTensorField& M
)
{
    const label n = s.size();
    M.setSize(n);
    #pragma omp parallel for schedule(dynamic, 256)
    for (label i = 0; i < n; ++i)
    {
        // (r_j - r_i) (x) grad W_ij = -g r_ij r_ij, g = (dW/dr)/r
        symmTensor Mi(Zero);
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            Mi -= s.m[j]/s.rho[j]*s.gradW[k]*sqr(s.x[i] - s.x[j]);
        }
        M[i] = Mi;
    }
    if (walls)
    {
        boundaryModel::addWallSums
        (
            s, M,
            [&](label, label b, const vector& rib, scalar r, scalar hi, scalar hb)
            {
                return symmTensor(-s.mb[b]/rho0*W.dWdr(r, hi, hb)/r*sqr(rib));
            }
        );
    }
}


Foam::symmTensor Foam::gradientCorrectionModels::bonetLok::guardedInverse
(
    const symmTensor& M,
    const scalar minEigenvalue,
    const label emptyDir
)
{
    Eigen::Matrix3d A;
    A << M.xx(), M.xy(), M.xz(),
         M.xy(), M.yy(), M.yz(),
         M.xz(), M.yz(), M.zz();
    if (emptyDir >= 0)
    {
        A.row(emptyDir).setZero();
        A.col(emptyDir).setZero();
        A(emptyDir, emptyDir) = 1;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(A);
    const Eigen::Vector3d inv =
        eig.eigenvalues().cwiseMax(minEigenvalue).cwiseInverse();
    const Eigen::Matrix3d L =
        eig.eigenvectors()*inv.asDiagonal()*eig.eigenvectors().transpose();
    return symmTensor(L(0, 0), L(0, 1), L(0, 2), L(1, 1), L(1, 2), L(2, 2));
}


void Foam::gradientCorrectionModels::bonetLok::correct
(
    sphFluidState& s,
    const sphKernelTable& W,
    const bool walls,
    const scalar rho0
) const
{
    symmTensorField M;
    momentMatrix(s, W, walls, rho0, M);
    const label n = s.size();
    s.L.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        s.L[i] = guardedInverse(M[i], minEigenvalue_, s.emptyDir);
    }
}


void Foam::gradientCorrectionModels::bonetLok::describe(Ostream& os) const
{
    os  << "    gradientCorrection bonetLok: minEigenvalue " << minEigenvalue_
        << endl;
}
