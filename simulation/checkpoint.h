// Checkpoints of a floe run (issue 8; docs/reliability.md "Checkpoint and
// restart"): the whole state between two steps as named HDF5 arrays, in the
// layout of particles/state_archive.h (one group per owner: simulation,
// particles, bonds, neighbors, contacts, walls, sph, structure, coupling,
// output). Simulation::write_checkpoint and restore_checkpoint (defined in
// checkpoint.cc) fill and read them; each owning class saves its own members.
//
// A checkpoint is written atomically: into <file>.tmp, fsync'ed, the last
// checkpoint hard-linked to <name>.prev.h5, then renamed over <file>, and
// the directory fsync'ed. At every moment <file> is a complete checkpoint
// (the old or the new one), and a write that fails leaves both in place.
#pragma once

#include "particles/state_archive.h"

#include <functional>
#include <memory>
#include <string>

namespace floe::simulation
{
  /// checkpoint.h5 -> checkpoint.prev.h5 (the one before the last).
  std::string previous_checkpoint(const std::string &file);

  /// Write the arrays fill() puts into file, atomically (see above). Throws
  /// std::runtime_error naming the file if any step fails; the checkpoint
  /// that was there is then left as it was and no temporary file remains.
  void write_checkpoint_file(const std::string &file,
                             const std::function<void(particles::StateWriter &)> &fill);

  /// A checkpoint opened for reading. open() returns nullptr with the reason
  /// in why if the file is missing or HDF5 cannot read it (a truncated or
  /// damaged file); the reader's own calls throw particles::StateError for
  /// an absent or misshapen array.
  std::unique_ptr<particles::StateReader> open_checkpoint(const std::string &file,
                                                          std::string &why);
} // namespace floe::simulation
