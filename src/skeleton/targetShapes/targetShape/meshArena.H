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
    Foam::meshArena, Foam::meshArenaAllocator

Description
    The allocator of CGAL's surface mesher in meshSurface.C
    (CGAL_ALLOCATOR there): a bump allocator over one reserved address
    range. The mesher orders its queues by cell and vertex addresses, so
    with the heap's addresses the same dictionary meshed differently with
    the case's path (another STL in another folder). Here every mesh's
    objects lie in allocation order from the range's start, so the same
    input gives the same surface. Freed memory is reused only by rewind(),
    between meshes.

\*---------------------------------------------------------------------------*/

#ifndef meshArena_H
#define meshArena_H

#include <cstddef>
#include <new>

namespace Foam
{

class meshArena
{
    static char* base_;
    static std::size_t used_;
    static std::size_t size_;

public:

    //- n bytes, aligned for any type; throws std::bad_alloc when the
    //  range (8 GiB of address space, committed only as touched) is full
    static void* allocate(std::size_t n);

    //- Start again from the range's beginning (no object may be alive)
    static void rewind() { used_ = 0; }
};


template<class T>
struct meshArenaAllocator
{
    typedef T value_type;

    meshArenaAllocator() = default;
    template<class U> meshArenaAllocator(const meshArenaAllocator<U>&) {}

    T* allocate(std::size_t n)
    {
        return static_cast<T*>(meshArena::allocate(n*sizeof(T)));
    }
    void deallocate(T*, std::size_t) {}

    template<class U> struct rebind { typedef meshArenaAllocator<U> other; };
    template<class U> bool operator==(const meshArenaAllocator<U>&) const { return true; }
    template<class U> bool operator!=(const meshArenaAllocator<U>&) const { return false; }
};

} // End namespace Foam

#endif
