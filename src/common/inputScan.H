/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Namespace
    Foam::inputScan

Description
    A dictionary file read as tokens before any tool parses it for real:
    a keyword given twice in one block (`c0 24; c0 2.4;`, two kernel
    blocks; OpenFOAM keeps the last without a word) and a number that is
    not finite or beyond +-maxInput (1e999, 1e300: arithmetic on it ends
    in SIGFPE) are FatalIOErrors naming the file, the line and the
    keyword. The scan holds the floating-point traps, so reading 1e999
    itself cannot raise SIGFPE. #include'd files are scanned as their own
    blocks: a file that includes defaults may override them.

\*---------------------------------------------------------------------------*/

#ifndef inputScan_H
#define inputScan_H

#include "IFstream.H"
#include "error.H"
#include "OSspecific.H"

#include <cfenv>
#include <cmath>
#include <set>
#include <string>

namespace Foam
{
namespace inputScan
{

//- The largest magnitude any number in an input may have
constexpr scalar maxInput = 1e15;


//- Floating-point traps held for a scope (restored at its end)
class fpeHold
{
    std::fenv_t env_;

public:

    fpeHold() { std::feholdexcept(&env_); }
    ~fpeHold() { std::feclearexcept(FE_ALL_EXCEPT); std::fesetenv(&env_); }
};


namespace detail
{

[[noreturn]] inline void fail
(
    const fileName& file,
    const label line,
    const std::string& what
)
{
    FatalIOError("inputScan", __FILE__, __LINE__, file, line, line)
        << what.c_str() << exit(FatalIOError);
    std::abort();
}


inline void scanFile(const fileName& file, label depth);


struct scanner
{
    IFstream is;
    const fileName file;
    const label depth;
    token t;

    scanner(const fileName& f, const label d) : is(f), file(f), depth(d) {}

    bool next()
    {
        is.read(t);
        if (is.eof() && !t.good()) return false;
        if (is.bad() || t.error())
        {
            fail
            (
                file, is.lineNumber(),
                "a value here cannot be read (a number beyond the range of a"
                " double, such as 1e999, or a damaged token)"
            );
        }
        return !is.eof() && t.good();
    }

    void number(const std::string& key)
    {
        if (!t.isNumber()) return;
        const scalar x = t.number();
        if (!std::isfinite(x) || mag(x) > maxInput)
        {
            OStringStream os;
            os  << "keyword '" << key.c_str() << "': " << x << " is out of range:"
                << " every number in an input must be finite and within +-"
                << maxInput;
            fail(file, t.lineNumber(), os.str());
        }
    }

    // A #directive at a keyword's place: #include's file is scanned as its
    // own block; the others take one argument
    void directive()
    {
        const word d(t.wordToken());
        if (!next()) return;
        if
        (
            (d == "#include" || d == "#sinclude" || d == "#includeIfPresent")
         && t.isString()
        )
        {
            fileName f(t.stringToken());
            f.expand();
            if (!f.isAbsolute()) f = file.path()/f;
            if (isFile(f)) scanFile(f, depth + 1);
        }
    }

    // A value up to ';' at its own nesting; dictionaries inside lists are
    // blocks of their own
    void value(const std::string& key)
    {
        label nest = 0;
        while (next())
        {
            if (t.isPunctuation())
            {
                const token::punctuationToken p = t.pToken();
                if (p == token::END_STATEMENT && nest == 0) return;
                if (p == token::BEGIN_LIST || p == token::BEGIN_SQR) ++nest;
                else if (p == token::END_LIST || p == token::END_SQR) --nest;
                else if (p == token::BEGIN_BLOCK) block(true);
                else if (p == token::END_BLOCK && nest == 0)
                {
                    is.putBack(t);
                    return;
                }
            }
            else
            {
                number(key);
            }
        }
    }

    void block(const bool braced)
    {
        std::set<std::string> keys;
        while (next())
        {
            if (t.isPunctuation())
            {
                if (t.pToken() == token::END_BLOCK && braced) return;
                continue;
            }
            if (t.isWord() && t.wordToken().size() && t.wordToken()[0] == '#')
            {
                directive();
                continue;
            }
            if (t.isVariable() || (t.isWord() && t.wordToken()[0] == '$'))
            {
                value("");
                continue;
            }
            if (!(t.isWord() || t.isString()))
            {
                number("");
                continue;
            }
            const std::string key(t.isWord() ? t.wordToken() : t.stringToken());
            const label line = t.lineNumber();
            if (!keys.insert(key).second && key != "FoamFile")
            {
                fail
                (
                    file, line,
                    "keyword '" + key + "' is given twice in this block:"
                    " OpenFOAM would keep the last without a word; give it once"
                );
            }
            if (!next()) return;
            if (t.isPunctuation() && t.pToken() == token::BEGIN_BLOCK)
            {
                block(true);
            }
            else if (!(t.isPunctuation() && t.pToken() == token::END_STATEMENT))
            {
                // The value's first token is the value's (a list's '(')
                is.putBack(t);
                value(key);
            }
        }
    }
};


inline void scanFile(const fileName& file, const label depth)
{
    if (depth > 10) return;
    scanner s(file, depth);
    if (!s.is.good()) return;
    s.block(false);
}

} // End namespace detail


//- Scan one input file (absent: left to the tool that needs it)
inline void file(const fileName& path)
{
    if (!isFile(path)) return;
    fpeHold hold;
    detail::scanFile(path, 0);
}

} // End namespace inputScan
} // End namespace Foam

#endif
