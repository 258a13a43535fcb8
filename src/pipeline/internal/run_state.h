#pragma once
// How a checkpoint saves what the sinks keep over a run that belongs to other modules' types
// (common/state_archive.h): the frames and masks kept for the previews, and the .pvd entries.
#include <filesystem>

#include "io/tiff.h"
#include "io/vtk_xml.h"
#include "render/volume.h"

namespace filosim {

/// A volume kept for the previews: its grid only. Restored, it is that grid filled with zeros
/// (a mask that had no labels); use persist_written_volume for one with values.
template <class Archive>
void persist_grid(Archive& archive, VolumeU16& volume) {
  Vec3i dims = volume.dims();
  Vec3 voxel_size = volume.voxel_size_um(), origin = volume.origin_um();
  archive(dims)(voxel_size)(origin);
  if constexpr (Archive::reads) volume = VolumeU16(dims, voxel_size, origin);
}

/// A kept volume that the run wrote as `file` (a frame or a mask, uint8 or uint16: exact): the
/// checkpoint holds its grid, the values are read back from the file, so that a checkpoint
/// does not copy the largest outputs every frame.
template <class Archive>
void persist_written_volume(Archive& archive, VolumeU16& volume,
                            const std::filesystem::path& file) {
  persist_grid(archive, volume);
  if constexpr (Archive::reads) {
    const TiffStack stack = read_tiff_stack(file);
    if (stack.dims != volume.dims()) {
      throw std::runtime_error(file.string() + " does not hold the frame the checkpoint kept");
    }
    for (std::size_t n = 0; n < volume.size(); ++n) {
      volume[n] = static_cast<std::uint16_t>(stack.values[n]);
    }
  }
}

template <class Archive>
void persist(Archive& archive, PvdDataSet& dataset) {
  archive(dataset.time_s)(dataset.file)(dataset.part);
}

}  // namespace filosim
