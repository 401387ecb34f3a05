/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    std::ostream output of the few Foam types the tests print in messages
    (gtest messages are std::ostreams, not Foam::Ostreams)
\*---------------------------------------------------------------------------*/

#ifndef sphUnitTests_testPrint_H
#define sphUnitTests_testPrint_H

#include "vector.H"
#include "FixedList.H"
#include <ostream>

namespace Foam
{

inline std::ostream& operator<<(std::ostream& os, const vector& v)
{
    return os << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
}

inline std::ostream& operator<<(std::ostream& os, const FixedList<label, 3>& c)
{
    return os << '(' << c[0] << ' ' << c[1] << ' ' << c[2] << ')';
}

} // End namespace Foam

#endif
