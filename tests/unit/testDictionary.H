/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    The tests' dictionaries from text, and the message of the IOerror a
    call throws (the bad-input tests read it)
\*---------------------------------------------------------------------------*/

#ifndef sphUnitTests_testDictionary_H
#define sphUnitTests_testDictionary_H

#include "dictionary.H"
#include "IStringStream.H"
#include "error.H"
#include <gtest/gtest.h>
#include <functional>
#include <string>

namespace sphUnitTests
{

//- Dictionary from "key value; ..." text
inline Foam::dictionary dict(const std::string& text)
{
    Foam::IStringStream is(text);
    return Foam::dictionary(is);
}

//- Message of the IOerror f throws ("" and a failure if none)
inline std::string ioErrorOf(const std::function<void()>& f)
{
    try { f(); }
    catch (const Foam::IOerror& err) { return err.message(); }
    ADD_FAILURE() << "no Foam::IOerror thrown";
    return "";
}

} // End namespace sphUnitTests

#endif
