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
    Foam::smoothingLengthModel

Description
    Base class of the smoothing-length (kernel length) models, selected by
    `smoothingLength { type <name>; }`. Every particle carries its own h;
    a model sets it before the density is summed. Adaptive models (seed
    ch. 4.4) belong to this family.

SourceFiles
    smoothingLengthModel.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingLengthModel_H
#define smoothingLengthModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "sphFluidState.H"
#include "sphKernelTable.H"
#include "tmp.H"
#include "labelList.H"
#include <functional>

namespace Foam
{

class smoothingLengthModel
{
public:

    TypeName("smoothingLengthModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        smoothingLengthModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit smoothingLengthModel(const dictionary&) {}

    static autoPtr<smoothingLengthModel> New(const dictionary& dict);

    virtual ~smoothingLengthModel() = default;

    //- Set h once the particles are read
    virtual void initialise(sphFluidState& s) = 0;

    //- Summation density at the particles' current h, walls included,
    //  leaving the cloud's own density alone: an adaptive model's pilot.
    //  Only where select(i) holds (an empty select: everywhere; others
    //  hold 0). The cloud may re-sort the particles first, so select is
    //  asked after that, of the state as it then is. Given dRhodh, it
    //  also fills it with sum_j m_j dW(r_ij, h_i)/dh_i (fluid pairs).
    using selector = std::function<bool(label)>;
    using densityFunction =
        std::function<tmp<scalarField>(const selector&, scalarField* dRhodh)>;

    //- True for the conservative variable-h form (gradH): the cloud sums
    //  each density with the particle's own h, rho_i = sum_j m_j W(r_ij, h_i),
    //  and weights the pressure force by the model's s.omega
    virtual bool conservative() const { return false; }

    //- A model that cannot run decomposed yet says so (the contour sums
    //  look up the fluid particle nearest to each skeleton node, which is
    //  not reduced across processors)
    virtual bool serialOnly() const { return false; }

    //- The control particles (positions, kernel lengths), each step when
    //  there is control; models that fit kernels at them use them
    virtual void setControl(const pointField&, const scalarField&) {}

    //- Update h for the current positions; false if h did not change
    virtual bool correct
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const densityFunction& density
    ) = 0;
};

} // End namespace Foam

#endif
