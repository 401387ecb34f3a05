/*---------------------------------------------------------------------------*\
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

namespace Foam
{

template<class EnumType>
EnumType readEnum
(
    const Enum<EnumType>& names,
    const word& keyword,
    const dictionary& dict,
    const EnumType deflt
)
{
    const word w = dict.getOrDefault<word>(keyword, names[deflt]);
    if (!names.found(w))
    {
        FatalIOErrorInFunction(dict)
            << keyword << ' ' << w << ": unknown (valid: "
            << names.sortedToc() << ")" << exit(FatalIOError);
    }
    return names[w];
}

} // End namespace Foam

#endif
