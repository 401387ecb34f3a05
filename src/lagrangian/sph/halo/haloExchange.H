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
    Foam::haloExchange

Description
    The ghosts other processors refer to this one, and the particles this
    one refers to them (processorHalo builds the lists at every
    neighbour-list build): each exchange sends the listed particles'
    values of one or more per-particle fields and writes the values
    received into their ghost slots. Collective: in a parallel run every
    processor makes the same calls in the same order. Serial: no-op.

\*---------------------------------------------------------------------------*/

#ifndef haloExchange_H
#define haloExchange_H

#include "PstreamBuffers.H"
#include "UIndirectList.H"
#include "labelList.H"

namespace Foam
{

class haloExchange
{
    //- Per processor: the local particles referred to it
    labelListList send_;

    //- Per processor: the start of its ghosts in recvSlot_ (nProcs + 1)
    labelList recvStart_;

    //- The ghost slot of each value received, processors in order
    labelList recvSlot_;

    //- Bytes this processor sent, and exchanges made, since the start
    mutable double bytesSent_ = 0;
    mutable label nExchanges_ = 0;

    template<class Type>
    void pack(UOPstream& os, const labelList& send, const label nFluid, const List<Type>& f) const
    {
        // A field a model does not use (empty) goes as an empty list
        if (f.size() >= nFluid)
        {
            os << List<Type>(UIndirectList<Type>(f, send));
            bytesSent_ += send.size()*sizeof(Type);
        }
        else
        {
            os << List<Type>();
        }
    }

    template<class Type>
    void unpack(UIPstream& is, const label proci, const label nAll, const label nFluid, List<Type>& f) const
    {
        List<Type> v;
        is >> v;
        if (v.empty()) return;
        if (f.size() < nAll) f.setSize(nAll);
        for (label k = recvStart_[proci]; k < recvStart_[proci + 1]; ++k)
        {
            f[nFluid + recvSlot_[k]] = v[k - recvStart_[proci]];
        }
    }

public:

    static bool active() { return Pstream::parRun(); }

    void clear()
    {
        send_.clear();
        recvStart_.clear();
        recvSlot_.clear();
    }

    void set(labelListList&& send, labelList&& recvStart, labelList&& recvSlot)
    {
        send_ = std::move(send);
        recvStart_ = std::move(recvStart);
        recvSlot_ = std::move(recvSlot);
    }

    label nReceived() const { return recvSlot_.size(); }

    label nSent() const
    {
        label n = 0;
        for (const labelList& s : send_) n += s.size();
        return n;
    }

    double bytesSent() const { return bytesSent_; }
    label nExchanges() const { return nExchanges_; }

    //- Send each field's referred values; write those received at
    //  f[nFluid + slot], f sized nAll (fluid + ghosts) first
    template<class... Fields>
    void exchange(const label nFluid, const label nAll, Fields&... f) const
    {
        if (!active()) return;
        ++nExchanges_;
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        forAll(send_, proci)
        {
            if (send_[proci].empty()) continue;
            UOPstream os(proci, buffers);
            (pack(os, send_[proci], nFluid, f), ...);
        }
        buffers.finishedSends();
        for (label proci = 0; proci < Pstream::nProcs(); ++proci)
        {
            if (recvStart_.empty() || recvStart_[proci + 1] == recvStart_[proci]) continue;
            UIPstream is(proci, buffers);
            (unpack(is, proci, nAll, nFluid, f), ...);
        }
    }
};

} // End namespace Foam

#endif
