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
    Foam::gradientCorrectionModel

Description
    Base class of the kernel-gradient corrections of the pair pass: per
    particle a matrix L_i (s.L) by which the pressure pair terms (and
    artificial viscosity's, which shares their gradient) and the walls'
    take grad W, with (L_i + L_j)/2 in a fluid pair so that momentum is
    still conserved. Every pressure solver uses it. Selected by
        gradientCorrection { type none|bonetLok; }
    (default none: grad W as the kernel gives it).

SourceFiles
    gradientCorrectionModel.C

\*---------------------------------------------------------------------------*/

#ifndef gradientCorrectionModel_H
#define gradientCorrectionModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "sphFluidState.H"
#include "sphKernelTable.H"

namespace Foam
{

class gradientCorrectionModel
{
public:

    TypeName("gradientCorrectionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        gradientCorrectionModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit gradientCorrectionModel(const dictionary&) {}

    //- `type none` when the dictionary is empty or absent
    static autoPtr<gradientCorrectionModel> New(const dictionary& dict);

    virtual ~gradientCorrectionModel() = default;

    //- False for `none`
    virtual bool active() const { return true; }

    //- s.L for the fluid particles on the current lists and pair
    //  gradients (walls: their particles at volume m_b/rho0); none: empty
    virtual void correct
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const bool walls,
        const scalar rho0
    ) const = 0;

    virtual void describe(Ostream& os) const {}
};

} // End namespace Foam

#endif
