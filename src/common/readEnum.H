/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Function
    Foam::readEnum

Description
    An enumerated keyword with a default, read so that a bad value is a
    FatalIOError naming the dictionary, the keyword and the valid choices
    (Enum's own message leaves out the keyword).

\*---------------------------------------------------------------------------*/

#ifndef readEnum_H
#define readEnum_H

#include "dictionary.H"
#include "Enum.H"
#include "error.H"
#include "keywords.H"

namespace Foam
{

//- The value named w, or a FatalIOError with the valid names
template<class EnumType>
EnumType enumValue
(
    const Enum<EnumType>& names,
    const word& keyword,
    const dictionary& dict,
    const word& w
)
{
    if (!names.found(w))
    {
        FatalIOErrorInFunction(dict)
            << keyword << ' ' << w << ": unknown (valid: "
            << names.sortedToc() << ")" << exit(FatalIOError);
    }
    return names[w];
}


template<class EnumType>
EnumType readEnum
(
    const Enum<EnumType>& names,
    const word& keyword,
    const dictionary& dict,
    const EnumType deflt
)
{
    return enumValue
    (
        names, keyword, dict,
        keywords::getOrDefault<word>(dict, keyword, names[deflt])
    );
}

//- The same without a default: the keyword must be given
template<class EnumType>
EnumType readEnum
(
    const Enum<EnumType>& names,
    const word& keyword,
    const dictionary& dict
)
{
    return enumValue(names, keyword, dict, keywords::get<word>(dict, keyword));
}

} // End namespace Foam

#endif
