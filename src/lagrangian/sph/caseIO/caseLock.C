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

#include "caseLock.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "error.H"
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <fcntl.h>
#include <unistd.h>
#include <sys/file.h>
#include <sys/stat.h>

const Foam::word Foam::caseLock::lockName(".sphFoam.lock");

namespace
{

using namespace Foam;

// The lock held, released by exit() too (a FatalError does not unwind)
caseLock* held = nullptr;

void releaseAtExit()
{
    if (held) held->release();
}

std::string contents(const int fd)
{
    std::string text;
    char buf[256];
    ::lseek(fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0; ) text.append(buf, n);
    return text;
}

bool sameFile(const int fd, const fileName& file)
{
    struct stat a, b;
    return ::fstat(fd, &a) == 0 && ::stat(file.c_str(), &b) == 0
        && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

} // End anonymous namespace


Foam::string Foam::caseLock::take()
{
    // Retried when the holder removed the file between our open and flock
    for (int attempt = 0; attempt < 20; ++attempt)
    {
        const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0)
        {
            return "cannot open the lock file " + file_ + ": "
                + std::strerror(errno) + ". A run needs to write in its case";
        }
        // What the file says: "pid <pid> host <host>" (empty: new)
        std::istringstream is(contents(fd));
        std::string pidKey, hostKey, host;
        long pid = -1;
        is >> pidKey >> pid >> hostKey >> host;
        const std::string holder =
            pid > 0 ? "sphFoam process " + std::to_string(pid) + " on host " + host
          : std::string("another sphFoam run (starting)");

        if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
        {
            const int err = errno;
            ::close(fd);
            if (err == EWOULDBLOCK)
            {
                return "the case " + file_.path() + " is in use: " + holder
                    + " holds its lock file " + file_ + ". One run per case:"
                    " wait for that run to end, or stop it with kill -TERM "
                    + std::to_string(pid) + " (it writes the time and exits)";
            }
            return "cannot lock " + file_ + ": " + std::strerror(err);
        }
        if (!sameFile(fd, file_))
        {
            ::close(fd);
            continue;
        }
        if (host.size() && host != hostName())
        {
            ::close(fd);
            return "the lock file " + file_ + " was written by " + holder
                + ", another host, whose lock cannot be seen from here."
                " If no run is there, remove the file and start again";
        }
        if (pidKey.size())
        {
            const bool alive = pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM);
            WarningInFunction
                << "stale lock file " << file_.c_str() << " of " << holder.c_str()
                << (alive ? " (a process with that pid runs, but does not hold it)"
                          : " (no such process: a run that was killed)")
                << ": taken over" << endl;
        }
        const std::string mine =
            "pid " + std::to_string(Foam::pid()) + " host " + hostName() + "\n";
        if
        (
            ::ftruncate(fd, 0) != 0
         || ::pwrite(fd, mine.data(), mine.size(), 0) != ssize_t(mine.size())
        )
        {
            const int err = errno;
            ::close(fd);
            return "cannot write the lock file " + file_ + ": " + std::strerror(err);
        }
        fd_ = fd;
        return string();
    }
    return "cannot take the lock file " + file_ + ": it keeps being replaced";
}


Foam::caseLock::caseLock(const fileName& casePath)
:
    file_(casePath/lockName),
    fd_(-1)
{
    string refused;
    if (Pstream::master())
    {
        refused = take();
        if (fd_ >= 0)
        {
            static bool registered = false;
            if (!registered) std::atexit(releaseAtExit);
            registered = true;
            held = this;
        }
    }
    Pstream::scatter(refused);
    if (!refused.empty())
    {
        FatalErrorInFunction << refused.c_str() << exit(FatalError);
    }
}


Foam::caseLock::~caseLock()
{
    release();
}


void Foam::caseLock::release()
{
    if (fd_ < 0) return;
    if (sameFile(fd_, file_)) ::unlink(file_.c_str());
    ::close(fd_);
    fd_ = -1;
    if (held == this) held = nullptr;
}
