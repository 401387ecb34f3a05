/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "writeCheck.H"
#include "OSspecific.H"
#include "DynamicList.H"
#include <cerrno>
#include <cstring>
#include <fstream>
#include <fcntl.h>
#include <unistd.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <limits.h>
#include <stdlib.h>

namespace
{

using namespace Foam;

// fsync a file or folder by name; errno on failure
int syncPath(const fileName& path, const bool dir)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (dir ? O_DIRECTORY : 0));
    if (fd < 0) return errno;
    const int err = ::fsync(fd) == 0 ? 0 : errno;
    ::close(fd);
    return err;
}

// Depth first: a folder is synced after what is in it
string checkTree(const fileName& dir, int& errorNo)
{
    for (const fileName& f : readDir(dir, fileName::FILE, false, false))
    {
        const fileName file(dir/f);
        struct stat st;
        if (::stat(file.c_str(), &st) != 0)
        {
            errorNo = errno;
            return file + ": " + std::strerror(errorNo);
        }
        if (st.st_size == 0) return file + " is empty";
        if (!writeCheck::finished(file)) return file + " is cut short";
        if ((errorNo = syncPath(file, false)) != 0)
        {
            return "fsync of " + file + ": " + std::strerror(errorNo);
        }
    }
    for (const fileName& d : readDir(dir, fileName::DIRECTORY, false, false))
    {
        const string bad(checkTree(dir/d, errorNo));
        if (!bad.empty()) return bad;
    }
    if ((errorNo = syncPath(dir, true)) != 0)
    {
        return "fsync of " + dir + ": " + std::strerror(errorNo);
    }
    return string();
}

} // End anonymous namespace


bool Foam::writeCheck::finished(const fileName& file)
{
    if (file.hasExt("gz")) return true;
    std::ifstream is(file.c_str(), std::ios::binary | std::ios::ate);
    const std::streamoff size = is.tellg();
    if (!is.good() || size <= 0) return false;
    const std::streamoff n = std::min<std::streamoff>(size, 200);
    std::string tail(n, '\0');
    is.seekg(size - n);
    is.read(&tail[0], n);
    tail.erase(tail.find_last_not_of(" \n\r\t") + 1);
    const std::string last(tail.substr(tail.rfind('\n') + 1));
    return last.size() > 6 && last.compare(0, 4, "// *") == 0
        && last.compare(last.size() - 2, 2, "//") == 0;
}


Foam::string Foam::writeCheck::check(const fileName& dir, int& errorNo)
{
    errorNo = 0;
    if (!isDir(dir)) return dir + " was not created";
    return checkTree(dir, errorNo);
}


bool Foam::writeCheck::syncDir(const fileName& dir)
{
    return syncPath(dir, true) == 0;
}


double Foam::writeCheck::freeBytes(const fileName& path)
{
    struct statvfs fs;
    if (::statvfs(path.c_str(), &fs) != 0) return -1;
    return double(fs.f_bavail)*fs.f_frsize;
}


Foam::string Foam::writeCheck::fileSystem(const fileName& path)
{
    // The longest mount point that holds the path (/proc/self/mounts)
    char real[PATH_MAX];
    const std::string p(::realpath(path.c_str(), real) ? real : path.c_str());
    std::ifstream mounts("/proc/self/mounts");
    std::string device, dir, type, rest, bestDir("?"), bestDevice("?"), bestType("?");
    while (mounts >> device >> dir >> type && std::getline(mounts, rest))
    {
        const bool holds =
            dir == "/"
         || (p.compare(0, dir.size(), dir) == 0 && (p.size() == dir.size() || p[dir.size()] == '/'));
        if (holds && (bestDir == "?" || dir.size() >= bestDir.size()))
        {
            bestDir = dir; bestDevice = device; bestType = type;
        }
    }
    struct statvfs fs;
    std::string space("free space unknown");
    if (::statvfs(path.c_str(), &fs) == 0)
    {
        space =
            std::to_string(fs.f_bavail*fs.f_frsize/1024) + " of "
          + std::to_string(fs.f_blocks*fs.f_frsize/1024) + " kB free";
    }
    return bestDir + " (" + bestDevice + ", " + bestType + "): " + space;
}
