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
    Foam::sphKernel

Description
    Base class of the SPH smoothing kernels (seed eqs. 2.3-2.10), selected by
    `kernel { type <name>; }` in constant/<cloud>Properties.

    Every kernel has compact support of radius kappa*h with kappa = 2, so the
    same h means the same support whichever kernel a case picks. A kernel is
    W(r, h) = sigma_d/h^d f(r/h); derived classes give f, its derivatives and
    the d-dimensional normalisation sigma_d. The hot loops never call these
    virtuals: they use the tabulated copy (sphKernelTable) built from them.

SourceFiles
    sphKernel.C
    sphKernelNew.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernel_H
#define sphKernel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "vector.H"

namespace Foam
{

class sphKernelTable;

class sphKernel
{
protected:

        //- Number of space dimensions (2 or 3)
        const label nDim_;

        //- Integer power h^n without pow()
        static inline scalar powInt(const scalar h, const label n)
        {
            scalar r = 1;
            for (label i = 0; i < n; ++i) r *= h;
            return r;
        }

public:

    //- Support radius over smoothing length, common to all kernels
    static constexpr scalar kappa = 2;

    TypeName("sphKernel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphKernel,
        dictionary,
        (const dictionary& dict, const label nDim),
        (dict, nDim)
    );

    // Constructors

        sphKernel(const dictionary& dict, const label nDim);

        //- Select from dictionary (keyword `type`); FatalIOError lists choices
        static autoPtr<sphKernel> New(const dictionary& dict, const label nDim);

    virtual ~sphKernel() = default;


    // Shape (q = r/h in [0, kappa]); overridden by single kernels

        virtual scalar f(const scalar q) const = 0;
        virtual scalar dfdq(const scalar q) const = 0;
        virtual scalar d2fdq2(const scalar q) const = 0;

        //- Normalisation for this kernel's nDim
        virtual scalar sigma() const = 0;


    // Kernel values; a composite set (Mueller 2003) overrides these

        label nDim() const { return nDim_; }

        virtual scalar W(const scalar r, const scalar h) const;

        //- dW/dr; the gradient is dWdr * r_ij/|r_ij|
        virtual scalar dWdr(const scalar r, const scalar h) const;

        //- d-dimensional Laplacian of W
        virtual scalar lapW(const scalar r, const scalar h) const;

        vector gradW(const vector& rij, const scalar h) const;


    // Lattices

        //- Kernel sum over a full square/cubic lattice of spacing dx
        //  around one of its points
        scalar latticeSum(const scalar dx, const scalar h) const;

        //- Mass that gives rho0 by summation on that lattice
        scalar latticeMass(const scalar rho0, const scalar dx, const scalar h) const
        {
            return rho0/latticeSum(dx, h);
        }

        //- The lattice spacing of particles of mass m (latticeMass inverted)
        scalar latticeSpacing(const scalar m, const scalar rho0, const scalar h) const;
};


} // End namespace Foam

#endif
