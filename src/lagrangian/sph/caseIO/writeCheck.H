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
    Foam::writeCheck

Description
    Is what a write left on disk whole? OpenFOAM's streams do not report
    a failure of their last flush (a full disk cuts the file short and the
    writer still returns), so the files are checked where they landed:
    each non-empty, an OpenFOAM file ending with its end divider, and
    synced to the disk (fsync, whose error is the device's own). Used by
    safeTimeWrite before a staged time is renamed into place, and by
    timeCompleteness on times already there.

SourceFiles
    writeCheck.C

\*---------------------------------------------------------------------------*/

#ifndef writeCheck_H
#define writeCheck_H

#include "fileName.H"
#include "string.H"

namespace Foam
{

class writeCheck
{
public:

    //- The file was finished by OpenFOAM: it ends with the end divider
    //  (ascii and binary alike); compressed files are not looked into
    static bool finished(const fileName& file);

    //- Check and sync everything under dir (files, then the folders): the
    //  first problem ("<file> is empty", "<file> is cut short", "fsync of
    //  <file>: <errno text>"), empty when all is whole and on the disk.
    //  errorNo gets the errno of a failed call (0 if none failed)
    static string check(const fileName& dir, int& errorNo);

    //- Sync a folder, so the renames made in it reach the disk
    static bool syncDir(const fileName& dir);

    //- The file system holding path: "<mount point> (<device>, <type>):
    //  <free> of <size> kB free"
    static string fileSystem(const fileName& path);

    //- Free bytes on the file system holding path (for the unprivileged)
    static double freeBytes(const fileName& path);
};

} // End namespace Foam

#endif
