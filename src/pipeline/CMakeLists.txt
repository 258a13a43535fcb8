filosim_add_module(pipeline
  SOURCES compare.cpp output_folder.cpp provenance.cpp run.cpp stage_plan.cpp
          internal/checkpoint.cpp internal/compare_report.cpp internal/engine_recorder.cpp
          internal/fem_engine.cpp internal/image_sink.cpp internal/label_sink.cpp
          internal/line_plot.cpp
          internal/mechanics_engine.cpp internal/mechanics_log.cpp internal/mesh_sink.cpp
          internal/previews.cpp internal/rigid_engine.cpp internal/run_report.cpp
  PUBLIC_DEPS filosim::scene filosim::io filosim::geometry
  PRIVATE_DEPS filosim::sim filosim::rigid filosim::render filosim::collision
               ext::bullet ext::cholmod ext::openblas ext::fftw ext::tiff ext::nlohmann_json
               ext::tbb)
