#pragma once
// PNG previews (stage output.previews; docs/outputs.md, "Previews"): maximum intensity projections
// of the first, middle and last frames side by side (XY above XZ, as the paper's Fig. 1), XY
// and XZ slices through each of those frames' centre (as Fig. 2), and the same for the labels
// in colour; every picture with a 5 µm scale bar.
#include <map>

#include "pipeline/internal/run_context.h"
#include "render/label_raster.h"
#include "render/volume.h"

namespace filosim::pipeline_internal {

void write_previews(const RunContext& context, const std::map<int, VolumeU16>& frames,
                    const std::map<int, LabelMasks>& labels);

}  // namespace filosim::pipeline_internal
