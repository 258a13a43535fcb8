// Optics benchmark (issue 9). Prints times and, for each, its ratio to a plain FFT measured in
// the same run:
//   1. one convolution (load, forward, multiply, inverse, store) of 336×288×144 and 672×560×144
//      floats against a plain forward + inverse r2c/c2r FFT of the same dims;
//   2. FFTW_ESTIMATE against FFTW_MEASURE: planning and execution (--no-measure skips it);
//   3. the whole optics per frame of the paper's two-cell frame (336×275×18 output voxels,
//      oversampling 2×2×8, phantom 672×550×144, every optics effect on), blurred by the FFT
//      (before) and by the separable passes fused with the axial sum (after), as a ratio.
// Usage: bench_optics [--threads N] [--repeats R] [--no-measure]
#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "common/random.h"
#include "common/stopwatch.h"
#include "render/convolution.h"
#include "render/microscope.h"
#include "render/psf.h"

namespace {

using filosim::FftConvolver;
using filosim::FftPlanning;
using filosim::Vec3;
using filosim::Vec3i;
using filosim::Volume;

// Wall time, and the process's CPU time (all threads): on a machine shared with other jobs the
// CPU time moves much less than the wall time, so both are printed.
struct Timing {
  double wall = 1e300;
  double cpu = 1e300;
};

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <class F>
Timing best_of(int repeats, F&& f) {
  Timing best;
  for (int r = 0; r < repeats; ++r) {
    const double cpu0 = cpu_seconds();
    filosim::Stopwatch clock;
    f();
    best.wall = std::min(best.wall, clock.seconds());
    best.cpu = std::min(best.cpu, cpu_seconds() - cpu0);
  }
  return best;
}

std::string ratio(const Timing& a, const Timing& b) {
  char text[96];
  std::snprintf(text, sizeof text, "%.3f s (cpu %.3f s), ratio %.2f (cpu %.2f)", a.wall, a.cpu,
                a.wall / b.wall, a.cpu / b.cpu);
  return text;
}

// A plain out-of-place r2c + c2r pair on `dims`, with the same FFTW set-up as FftConvolver
// (FFTW_ESTIMATE, the same job count, oneTBB running the jobs once a convolver has installed
// the callback): the floor under any FFT convolution of that size.
Timing plain_fft(const Vec3i& dims, int repeats) {
  const std::size_t n = static_cast<std::size_t>(dims.prod());
  const std::size_t nc = static_cast<std::size_t>(dims.x() / 2 + 1) * dims.y() * dims.z();
  float* real = fftwf_alloc_real(n);
  fftwf_complex* spectrum = fftwf_alloc_complex(nc);
  fftwf_plan_with_nthreads(FftConvolver::kFftJobs);
  fftwf_plan forward =
      fftwf_plan_dft_r2c_3d(dims.z(), dims.y(), dims.x(), real, spectrum, FFTW_ESTIMATE);
  fftwf_plan backward =
      fftwf_plan_dft_c2r_3d(dims.z(), dims.y(), dims.x(), spectrum, real, FFTW_ESTIMATE);
  std::fill(real, real + n, 1.0f);
  const Timing t = best_of(repeats, [&] {
    fftwf_execute(forward);
    fftwf_execute(backward);
  });
  fftwf_destroy_plan(forward);
  fftwf_destroy_plan(backward);
  fftwf_free(real);
  fftwf_free(spectrum);
  return t;
}

Volume confocal_psf() {
  filosim::PsfSpec spec;  // the scene defaults: Gaussian, confocal, NA 1.2, water
  filosim::PsfSampling sampling;
  sampling.voxel_size_um = Vec3(0.063, 0.063, 0.125);
  return filosim::make_psf(spec, sampling);
}

Volume random_volume(const Vec3i& dims) {
  Volume v(dims);
  filosim::RandomStream rng = filosim::RandomStream(1).child("bench");
  for (float& x : v.values()) x = static_cast<float>(rng.uniform());
  return v;
}

void convolution_against_plain_fft(const Volume& psf, int repeats) {
  std::printf("\n1. One convolution against a plain FFT of the volume's dims (PSF %d×%d×%d)\n",
              psf.nx(), psf.ny(), psf.nz());
  for (const Vec3i& dims : {Vec3i(336, 288, 144), Vec3i(672, 560, 144)}) {
    FftConvolver convolver(dims, psf);
    Volume v = random_volume(dims);
    const Timing conv = best_of(repeats, [&] { convolver.convolve(v); });
    const Timing plain = plain_fft(dims, repeats);
    const Timing plain_padded = plain_fft(convolver.padded_dims(), repeats);
    const Vec3i& p = convolver.padded_dims();
    std::printf("   %d×%d×%d, FFT box %d×%d×%d\n", dims.x(), dims.y(), dims.z(), p.x(), p.y(),
                p.z());
    std::printf("     plain FFT of the volume's dims   %.3f s (cpu %.3f s)\n", plain.wall,
                plain.cpu);
    std::printf("     plain FFT of the FFT box         %s\n", ratio(plain_padded, plain).c_str());
    std::printf("     convolution                      %s\n", ratio(conv, plain).c_str());
  }
}

void estimate_against_measure(const Volume& psf, int repeats) {
  const Vec3i dims(672, 560, 144);
  std::printf("\n2. FFTW_ESTIMATE against FFTW_MEASURE, %d×%d×%d\n", dims.x(), dims.y(), dims.z());
  double plan[2];
  Timing run[2];
  for (int m = 0; m < 2; ++m) {
    filosim::Stopwatch clock;
    FftConvolver convolver(dims, psf, m == 0 ? FftPlanning::estimate : FftPlanning::measure);
    const double setup = clock.seconds();
    plan[m] = convolver.planning_seconds();
    Volume v = random_volume(dims);
    run[m] = best_of(repeats, [&] { convolver.convolve(v); });
    std::printf(
        "   %-8s planning %.3f s (set-up with the PSF transform %.3f s), convolution %.3f s "
        "(cpu %.3f s)\n",
        m == 0 ? "ESTIMATE" : "MEASURE", plan[m], setup, run[m].wall, run[m].cpu);
  }
  std::printf("   ESTIMATE/MEASURE: execution %.2f (cpu %.2f), planning %.5f\n",
              run[0].wall / run[1].wall, run[0].cpu / run[1].cpu, plan[0] / plan[1]);
  if (run[0].wall > run[1].wall) {
    std::printf("   MEASURE's planning pays for itself after %.0f convolutions\n",
                (plan[1] - plan[0]) / (run[0].wall - run[1].wall));
  }
}

// Two ellipsoidal cells like the paper's two-cell scene, 0.5 particles per phantom voxel on
// average inside (1000 per µm³), textured.
void fill_two_cells(Volume& phantom) {
  const Vec3 centres[] = {{13, 17, 9}, {30, 18, 9}};
  const Vec3 radii[] = {{7, 5.5, 4}, {6.5, 6, 4}};
  for (int k = 0; k < phantom.nz(); ++k) {
    for (int j = 0; j < phantom.ny(); ++j) {
      float* row = phantom.row(j, k);
      for (int i = 0; i < phantom.nx(); ++i) {
        const Vec3 p = phantom.voxel_center_um(i, j, k);
        float value = 0.0f;
        for (int c = 0; c < 2; ++c) {
          if ((p - centres[c]).cwiseQuotient(radii[c]).squaredNorm() < 1.0) {
            value =
                static_cast<float>(0.5 * (1.0 + 0.5 * std::sin(3 * p.x()) * std::cos(2 * p.y())));
          }
        }
        row[i] = value;
      }
    }
  }
}

struct FrameOptics {
  Timing per_frame;
  std::vector<std::pair<std::string, filosim::StageTiming>> stages;
};

// The paper's two-cell frame through the whole microscope, blurred by `method`.
FrameOptics optics_of_paper_frame(filosim::BlurMethod method, int repeats) {
  filosim::Scene scene;
  scene.info.seed = 1;
  scene.microscope.has_voxel_size = true;
  scene.microscope.voxel_size_um = Vec3(0.126, 0.126, 1.0);
  scene.microscope.size = Vec3i(336, 275, 18);
  scene.microscope.oversampling = Vec3i(2, 2, 8);
  scene.effects.optics = {true, true, true, true, true, true};
  filosim::Stopwatch clock;
  filosim::Microscope microscope(scene, nullptr, method);
  const double setup = clock.seconds();
  const Vec3i dims = microscope.phantom_dims();
  Volume phantom = microscope.make_phantom();
  fill_two_cells(phantom);
  FrameOptics out;
  filosim::VolumeU16 grey;
  std::uint64_t frame = 0;
  out.per_frame = best_of(repeats, [&] { microscope.image(phantom, frame++, grey); });
  out.stages = microscope.stage_timings();
  const Volume& psf = *microscope.psf();
  if (const FftConvolver* fft = microscope.convolver()) {
    const Vec3i& p = fft->padded_dims();
    std::printf(
        "   FFT path:       phantom %d×%d×%d, FFT box %d×%d×%d, PSF %d×%d×%d, set-up %.3f s\n",
        dims.x(), dims.y(), dims.z(), p.x(), p.y(), p.z(), psf.nx(), psf.ny(), psf.nz(), setup);
  } else {
    std::printf("   separable path: phantom %d×%d×%d, PSF %d×%d×%d, set-up %.3f s\n", dims.x(),
                dims.y(), dims.z(), psf.nx(), psf.ny(), psf.nz(), setup);
  }
  return out;
}

void optics_per_frame(int repeats) {
  std::printf(
      "\n3. Optics per frame, paper two-cell frame 336×275×18, oversampling 2×2×8, every\n"
      "   effect on: the FFT path (before) against the separable path (after)\n");
  const FrameOptics before = optics_of_paper_frame(filosim::BlurMethod::fft, repeats);
  const FrameOptics after = optics_of_paper_frame(filosim::BlurMethod::automatic, repeats);
  const Timing plain = plain_fft(Vec3i(672, 550, 144), repeats);
  std::printf("   plain FFT of the phantom's dims   %.3f s (cpu %.3f s)\n", plain.wall, plain.cpu);
  std::printf("   whole optics, FFT path            %s to the plain FFT\n",
              ratio(before.per_frame, plain).c_str());
  std::printf("   whole optics, separable path      %s to the FFT path\n",
              ratio(after.per_frame, before.per_frame).c_str());
  std::printf("   %-26s %10s %10s %7s   (mean wall per frame)\n", "stage", "FFT [s]", "separable",
              "ratio");
  for (const auto& [name, b] : before.stages) {
    const double mb = b.seconds / static_cast<double>(b.calls);
    for (const auto& [other, a] : after.stages) {
      if (other != name) continue;
      const double ma = a.seconds / static_cast<double>(a.calls);
      std::printf("   %-26s %10.4f %10.4f %7.3f\n", name.c_str(), mb, ma, ma / mb);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  int threads = tbb::info::default_concurrency();
  int repeats = 3;
  bool measure = true;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--threads" && a + 1 < argc) threads = std::stoi(argv[++a]);
    if (arg == "--repeats" && a + 1 < argc) repeats = std::max(1, std::stoi(argv[++a]));
    if (arg == "--no-measure") measure = false;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  std::printf("bench_optics: %d threads, best of %d; ratios are to a plain FFT measured here\n",
              threads, repeats);
  const Volume psf = confocal_psf();
  convolution_against_plain_fft(psf, repeats);
  if (measure) estimate_against_measure(psf, repeats);
  optics_per_frame(repeats);
  return 0;
}
