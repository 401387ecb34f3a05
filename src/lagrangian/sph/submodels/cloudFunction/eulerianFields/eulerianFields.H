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
    Foam::cloudFunctions::eulerianFields

Description
    The cloud function `eulerianFields` (on when listed): the cloud on the
    case's mesh at every write time, alpha.<cloud>, U.<cloud> and
    p.<cloud>, each a Shepard-normalised SPH interpolation at the cell
    centres (seed 2.3): alpha = sum_j V_j W, U = sum_j V_j U_j W / alpha,
    V_j = m_j/rho_j, so ParaView and OpenFOAM's tools read the particles
    as a volume fraction beside an interFoam twin.

SourceFiles
    eulerianFields.C

\*---------------------------------------------------------------------------*/

#ifndef eulerianFields_H
#define eulerianFields_H

#include "cloudFunction.H"

namespace Foam
{
namespace cloudFunctions
{

class eulerianFields
:
    public cloudFunction
{

public:

    TypeName("eulerianFields");

    eulerianFields(const dictionary& dict, const sphCloud& cloud);

    virtual void write() const;
};

} // End namespace cloudFunctions
} // End namespace Foam

#endif
