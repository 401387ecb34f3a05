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
    Foam::keywords

Description
    Dictionary reads that remember what they asked for, so that a keyword
    nobody read is an error and not a silently ignored setting.

    Every model reads its dictionary through these functions (get,
    getOrDefault, found, subDict, optionalDict, ...): each call records the
    keyword as accepted in that dictionary, found or not, so a model
    declares its keywords by reading them and no list is kept by hand.
    Once a tool has built its models, check(dict) walks the dictionary:
    an entry whose keyword no code looked up is a FatalIOError naming the
    file, the line, the keyword, the nearest accepted one ("did you mean
    slip?") and every accepted one. A family given as a word where a
    dictionary belongs (`kernel wendlandC2;`) is a FatalIOError too.

    Shared parameters are not the dictionary's own settings and are not
    checked: entries read from an #include'd file, and entries used as
    $variables in the file.

\*---------------------------------------------------------------------------*/

#ifndef keywords_H
#define keywords_H

#include "dictionary.H"
#include "primitiveEntry.H"
#include "error.H"

#include <map>
#include <set>
#include <string>

namespace Foam
{
namespace keywords
{

//- What was looked up in one dictionary
struct usage
{
    std::set<std::string> read;
    bool whole = false;
};


//- One registry for the process (an inline function's static is shared by
//  every library that includes this header), by dictionary name: a copy a
//  model keeps (or extends) has its original's name, so what the model
//  reads through it counts in the original
inline std::map<std::string, usage>& registry()
{
    static std::map<std::string, usage> r;
    return r;
}


inline usage& usageOf(const dictionary& dict)
{
    return registry()[dict.name()];
}


//- Record keyword as accepted in dict
inline void mark(const dictionary& dict, const word& key)
{
    usageOf(dict).read.insert(key);
}


//- Every entry of dict is taken as a whole (handed on to code that reads
//  it by its own rules)
inline void markWhole(const dictionary& dict)
{
    usageOf(dict).whole = true;
}


//- Record keyword as accepted, and a dictionary under it as read whole
//  (an entry other code reads by its own rules: controlDict's functions)
inline void markWhole(const dictionary& dict, const word& key)
{
    mark(dict, key);
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (e && e->isDict()) markWhole(e->dict());
}


//- What was read in a renamed copy (a merge of two dictionaries, say)
//  counts as read in a dictionary it was made from
inline void readThrough(const dictionary& copy, const dictionary& original)
{
    auto iter = registry().find(copy.name());
    if (iter == registry().end()) return;
    if (iter->second.whole) markWhole(original);
    for (const std::string& key : iter->second.read)
    {
        mark(original, key);
        const entry* c = copy.findEntry(key, keyType::LITERAL);
        const entry* o = original.findEntry(key, keyType::LITERAL);
        if (c && o && c->isDict() && o->isDict()) readThrough(c->dict(), o->dict());
    }
}


inline bool found(const dictionary& dict, const word& key)
{
    mark(dict, key);
    return dict.found(key, keyType::LITERAL);
}


//- A keyword an earlier version read, given: FatalIOError saying what
//  replaced it (a case written for it would otherwise lose the setting)
inline void refuseMoved
(
    const dictionary& dict,
    const word& key,
    const std::string& replacement
)
{
    if (!dict.found(key, keyType::LITERAL)) return;
    FatalIOErrorInFunction(dict)
        << key << " is no longer read here: it is now " << replacement.c_str()
        << exit(FatalIOError);
}


template<class T>
T get(const dictionary& dict, const word& key)
{
    mark(dict, key);
    return dict.get<T>(key, keyType::LITERAL);
}


template<class T>
T getOrDefault(const dictionary& dict, const word& key, const T& deflt)
{
    mark(dict, key);
    return dict.getOrDefault<T>(key, deflt, keyType::LITERAL);
}


template<class T>
bool readIfPresent(const dictionary& dict, const word& key, T& value)
{
    mark(dict, key);
    return dict.readIfPresent<T>(key, value, keyType::LITERAL);
}


template<class T, class Predicate>
T getCheck(const dictionary& dict, const word& key, const Predicate& pred)
{
    mark(dict, key);
    return dict.getCheck<T>(key, pred, keyType::LITERAL);
}


//- The stream of an entry (a List<dictionary>, say)
inline ITstream& lookup(const dictionary& dict, const word& key)
{
    mark(dict, key);
    return dict.lookup(key, keyType::LITERAL);
}


//- A list of dictionaries (`frames ({...} {...});`), each named for its
//  place (key[i]) so that each is checked on its own
inline List<dictionary> dictList(const dictionary& dict, const word& key)
{
    List<dictionary> list(lookup(dict, key));
    forAll(list, i)
    {
        list[i].name() = dict.name() + '.' + key + '[' + Foam::name(i) + ']';
    }
    return list;
}


//- The sub-dictionary key, or nullptr when absent; a value given where a
//  dictionary belongs is a FatalIOError (`kernel wendlandC2;`)
inline const dictionary* findDict(const dictionary& dict, const word& key)
{
    mark(dict, key);
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (!e) return nullptr;
    if (!e->isDict())
    {
        FatalIOError
        (
            "keywords::findDict", __FILE__, __LINE__,
            dict.name(), e->startLineNumber(), e->endLineNumber()
        )   << key << " must be a dictionary, not a value: write it as"
            << nl << "    " << key << " { type "
            << (e->stream().size() ? e->stream()[0] : token())
            << "; ... }" << nl << "in " << dict.name().c_str() << exit(FatalIOError);
    }
    return &e->dict();
}


//- The sub-dictionary key, which must be present
inline const dictionary& subDict(const dictionary& dict, const word& key)
{
    const dictionary* d = findDict(dict, key);
    if (!d)
    {
        FatalIOError
        (
            "keywords::subDict", __FILE__, __LINE__,
            dict.name(), dict.startLineNumber(), dict.endLineNumber()
        )   << "Entry '" << key << "' not found: give " << key
            << " { type ...; } in " << dict.name() << exit(FatalIOError);
    }
    return *d;
}


//- The sub-dictionary key, or an empty one when absent
inline const dictionary& optionalDict(const dictionary& dict, const word& key)
{
    const dictionary* d = findDict(dict, key);
    return d ? *d : dictionary::null;
}


} // End namespace keywords
} // End namespace Foam

// The check of what was read
#include "keywordsCheck.H"

#endif
