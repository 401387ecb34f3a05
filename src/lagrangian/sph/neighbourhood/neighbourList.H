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
    Foam::neighbourList

Description
    Compressed neighbour lists (CSR): the neighbours of particle i are
    index()[offsets()[i] .. offsets()[i+1]). One contiguous array, so the
    SPH loops stream through memory.

\*---------------------------------------------------------------------------*/

#ifndef neighbourList_H
#define neighbourList_H

#include "labelList.H"
#include "DynamicList.H"

namespace Foam
{

class neighbourList
{
    labelList offsets_;
    DynamicList<label> index_;

    friend class cellGrid;

public:

    neighbourList() : offsets_(1, Zero) {}

    label size() const { return offsets_.size() - 1; }
    label begin(const label i) const { return offsets_[i]; }
    label end(const label i) const { return offsets_[i + 1]; }
    label operator[](const label k) const { return index_[k]; }
    label nPairs() const { return index_.size(); }
    const labelList& offsets() const { return offsets_; }
    const DynamicList<label>& index() const { return index_; }
};

} // End namespace Foam

#endif
