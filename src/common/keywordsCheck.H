/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Description
    keywords::check(dict): every entry of a dictionary must have been read
    through keywords.H; an unread one is a FatalIOError with the nearest
    accepted keyword. Included by keywords.H (not on its own).

\*---------------------------------------------------------------------------*/

#ifndef keywordsCheck_H
#define keywordsCheck_H

#include "IFstream.H"
#include "OSspecific.H"

#include <regex>
#include <fstream>
#include <sstream>

namespace Foam
{
namespace keywords
{

// * * * * * * * * * * * * * * * * The check * * * * * * * * * * * * * * * //

//- Levenshtein distance, for "did you mean"
inline label editDistance(const std::string& a, const std::string& b)
{
    std::vector<label> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i)
    {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j)
        {
            const label sub = prev[j - 1] + (a[i - 1] != b[j - 1]);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}


//- A file's raw text ("" when it cannot be read)
inline std::string fileText(const fileName& file)
{
    std::ifstream is(file);
    std::stringstream ss;
    if (is) ss << is.rdbuf();
    return ss.str();
}


//- The $variables a dictionary's file uses (its raw text, includes aside)
inline std::set<std::string> variablesUsed(const fileName& file)
{
    std::set<std::string> vars;
    const std::string text = fileText(file);
    static const std::regex ref(R"re(\$\{?:*([A-Za-z_][A-Za-z0-9_]*))re");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), ref);
         it != std::sregex_iterator(); ++it)
    {
        vars.insert((*it)[1].str());
    }
    return vars;
}


//- The keywords of the files a dictionary file #include's (shared
//  parameters, not the dictionary's own settings)
inline std::set<std::string> includedKeys(const fileName& file)
{
    std::set<std::string> keys;
    const std::string text = fileText(file);
    static const std::regex inc(R"re(#(s?include|includeIfPresent)\s+"([^"]+)")re");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), inc);
         it != std::sregex_iterator(); ++it)
    {
        fileName f((*it)[2].str());
        f.expand();
        if (!f.isAbsolute()) f = file.path()/f;
        if (!isFile(f)) continue;
        IFstream fs(f);
        const dictionary d(fs);
        for (const word& key : d.toc()) keys.insert(key);
    }
    return keys;
}


//- The file a dictionary name like /case/constant/sphProperties.kernel
//  (or ...sphInitDict.regions[0]) belongs to: its longest prefix ending
//  before a '.' that is a file
inline fileName fileOf(const dictionary& dict)
{
    const std::string& name = dict.name();
    for (size_t p = name.rfind('.'); p != std::string::npos && p > 0; p = name.rfind('.', p - 1))
    {
        if (isFile(name.substr(0, p))) return name.substr(0, p);
    }
    return name;
}


namespace detail
{

inline void check
(
    const dictionary& dict,
    const std::set<std::string>& vars
)
{
    auto iter = registry().find(dict.name());
    const bool known = iter != registry().end();
    if (known && iter->second.whole) return;
    static const std::set<std::string> none;
    const std::set<std::string>& read = known ? iter->second.read : none;

    for (const entry& e : dict)
    {
        const word key(e.keyword());
        if (key == "FoamFile") continue;
        if (read.count(key))
        {
            if (e.isDict()) check(e.dict(), vars);
            continue;
        }
        // Shared parameters: used as $key, or from an #include'd file
        if (vars.count(key)) continue;

        std::string nearest;
        label best = labelMax;
        for (const std::string& r : read)
        {
            const label d = editDistance(key, r);
            if (d < best) { best = d; nearest = r; }
        }
        const label close = max(label(2), label(key.size()/3));
        OSstream& msg = FatalIOError
        (
            "keywords::check", __FILE__, __LINE__,
            dict.name(), e.startLineNumber(), e.endLineNumber()
        );
        msg << "unknown keyword '" << key.c_str() << "' in "
            << dict.name().c_str();
        if (best <= close) msg << ": did you mean " << nearest.c_str() << '?';
        else msg << " (a parameter foamDictionary expanded out of an #include?"
            << " edit with foamDictionary -disableFunctionEntries)";
        msg << nl << "    valid keywords here: (";
        bool first = true;
        for (const std::string& r : read)
        {
            msg << (first ? "" : " ") << r.c_str();
            first = false;
        }
        msg << ")" << exit(FatalIOError);
    }
    // The records of this dictionary are spent: one read later under the
    // same name starts afresh
    if (known) registry().erase(iter);
}

} // End namespace detail


//- Every entry of dict (and of the sub-dictionaries read) must have been
//  looked up
inline void check(const dictionary& dict)
{
    const fileName file(fileOf(dict));
    std::set<std::string> shared(variablesUsed(file));
    const std::set<std::string> included(includedKeys(file));
    shared.insert(included.begin(), included.end());
    detail::check(dict, shared);
}

} // End namespace keywords
} // End namespace Foam

#endif
