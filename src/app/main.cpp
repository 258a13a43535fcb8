// The filosim command line: `filosim run`, `filosim compare`, `filosim validate`, help and
// version.
#include <boost/program_options.hpp>

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/interrupt.h"
#include "common/log.h"
#include "common/progress.h"
#include "common/version.h"
#include "pipeline/pipeline.h"
#include "scene/loader.h"
#include "scene/writer.h"

namespace po = boost::program_options;

namespace {

constexpr int kOk = 0, kRuntimeFailure = 1, kBadInput = 2;

const char* kUsage =
    R"(filosim: synthetic 3D time-lapse microscopy of interacting motile cells with filopodia

usage:
  filosim run SCENE -o OUT [--threads N] [--engine fem|rigid] [--force | --resume] [--quiet]
                                                     simulate SCENE, write the outputs into OUT
  filosim compare SCENE -o OUT [--threads N] [--force]
                                                     run SCENE with both engines, compare them
  filosim validate SCENE                             check SCENE, print it resolved (internal units)
  filosim help [COMMAND]                             this text, or a command's options
  filosim --version

exit codes:
  0    success
  1    runtime failure (numerical trouble, I/O error)
  2    bad input (scene, mesh or PSF file, command-line arguments; OUT refused, nothing to
       resume)
  130  interrupted (Ctrl-C, SIGINT); every file written so far is complete
  143  stopped by SIGTERM; every file written so far is complete

The scene format is described in docs/scene-format.md, the outputs in docs/outputs.md.
)";

struct Command {
  po::options_description options;
  po::positional_options_description positional;
};

// The commands that write an output folder (run, compare) share their options; run alone
// picks the engine, as compare runs both, and resumes a stopped run.
Command writing_command(const char* usage, const char* output_help, bool run_options) {
  Command c{po::options_description(usage), {}};
  auto add = c.options.add_options();
  add("scene", po::value<std::string>()->required(), "the scene file (TOML)")(
      "output,o", po::value<std::string>()->required(), output_help)(
      "threads", po::value<int>(), "worker threads, 0 = all cores (default: solver.threads)");
  if (run_options) {
    add("engine", po::value<std::string>(),
        "mechanics engine, fem or rigid (default: solver.engine)");
    add("resume", po::bool_switch(),
        "continue the stopped run in OUT from its last checkpoint (its last complete frame); "
        "the outputs are those of an uninterrupted run. Same scene and filosim version only; "
        "not with --force, not for engine rigid");
  }
  add("force", po::bool_switch(),
      "replace OUT also when it holds a filosim output that did not finish (a killed run); "
      "never a folder filosim did not write")("quiet,q", po::bool_switch(),
                                              "only warnings and errors; no progress bar")(
      "help,h", po::bool_switch(), "this help");
  c.positional.add("scene", 1);
  return c;
}

Command run_command() {
  return writing_command("filosim run SCENE -o OUT [options]",
                         "output folder (created; an earlier filosim run in it is replaced)", true);
}

Command compare_command() {
  return writing_command(
      "filosim compare SCENE -o OUT [options]",
      "output folder: OUT/fem and OUT/rigid hold the two runs, OUT/compare.md the comparison",
      false);
}

Command validate_command() {
  Command c{po::options_description("filosim validate SCENE"), {}};
  c.options.add_options()("scene", po::value<std::string>()->required(), "the scene file (TOML)")(
      "help,h", po::bool_switch(), "this help");
  c.positional.add("scene", 1);
  return c;
}

po::variables_map parse(const Command& c, const std::vector<std::string>& args) {
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(c.options).positional(c.positional).run(), vm);
  return vm;
}

void print_warnings(const filosim::Scene& scene) {
  for (const auto& w : scene.warnings) {
    filosim::log_warning(filosim::format_diagnostic(w));
  }
}

// The options run and compare share: output folder, threads, force, quiet.
filosim::RunOptions run_options(const po::variables_map& vm) {
  if (vm["quiet"].as<bool>()) filosim::set_log_level(filosim::LogLevel::warning);
  filosim::RunOptions options;
  options.output_folder = vm["output"].as<std::string>();
  if (vm.count("threads")) {
    if (vm["threads"].as<int>() < 0) {
      throw filosim::InputError({"", 0, 0, "--threads"}, "must be >= 0");
    }
    options.threads = vm["threads"].as<int>();
  }
  options.progress = !vm["quiet"].as<bool>() && filosim::Progress::stderr_is_terminal();
  options.force = vm["force"].as<bool>();
  options.resume = vm.count("resume") && vm["resume"].as<bool>();
  return options;
}

// What run and compare do before their own work: parse, answer --help (then nothing is
// returned), take the shared options, load the scene and say its warnings.
struct Prepared {
  po::variables_map vm;
  filosim::RunOptions options;
  filosim::Scene scene;
};

std::optional<Prepared> prepare(const Command& c, const std::vector<std::string>& args) {
  po::variables_map vm = parse(c, args);
  if (vm["help"].as<bool>()) {
    std::cout << c.options;
    return std::nullopt;
  }
  po::notify(vm);
  Prepared p{vm, run_options(vm), filosim::load_scene(vm["scene"].as<std::string>())};
  print_warnings(p.scene);
  return p;
}

int run(const std::vector<std::string>& args) {
  std::optional<Prepared> p = prepare(run_command(), args);
  if (!p) return kOk;
  if (p->vm.count("engine")) {
    const std::string& engine = p->vm["engine"].as<std::string>();
    if (engine != "fem" && engine != "rigid") {
      throw filosim::InputError({"", 0, 0, "--engine"},
                                "expected \"fem\" or \"rigid\", found \"" + engine + "\"");
    }
    p->scene.solver.engine = engine == "rigid" ? filosim::Engine::rigid : filosim::Engine::fem;
  }
  filosim::run_pipeline(p->scene, p->options);
  return kOk;
}

int compare(const std::vector<std::string>& args) {
  // Not an option of compare, but refused with its reason rather than as an unknown option.
  for (const std::string& a : args) {
    if (a == "--resume" || a.rfind("--resume=", 0) == 0) {
      throw filosim::InputError(
          {"", 0, 0, "--resume"},
          "filosim compare cannot resume a stopped comparison: its rigid run cannot be resumed "
          "(Bullet's solver keeps state, contact manifolds and warm-started constraints, that "
          "cannot be saved), so a resumed comparison would differ from an uninterrupted one; "
          "run it again with --force, which replaces the stopped comparison's folder");
    }
  }
  const std::optional<Prepared> p = prepare(compare_command(), args);
  if (!p) return kOk;
  filosim::compare_engines(p->scene, p->options);
  return kOk;
}

int validate(const std::vector<std::string>& args) {
  const Command c = validate_command();
  po::variables_map vm = parse(c, args);
  if (vm["help"].as<bool>()) {
    std::cout << c.options;
    return kOk;
  }
  po::notify(vm);
  const filosim::Scene scene = filosim::load_scene(vm["scene"].as<std::string>());
  print_warnings(scene);
  // The cost goes to stderr: stdout is the resolved scene, itself a valid scene file.
  for (const std::string& line : filosim::describe(filosim::check_scene_geometry(scene))) {
    filosim::log_info("estimate: " + line);
  }
  std::cout << filosim::write_resolved_scene(scene);
  return kOk;
}

int dispatch(int argc, char** argv) {
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty()) {
    std::cerr << kUsage;
    return kBadInput;
  }
  const std::string& command = all[0];
  const std::vector<std::string> rest(all.begin() + 1, all.end());
  if (command == "--version" || command == "version") {
    std::cout << "filosim " << filosim::version() << "\n";
    return kOk;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    if (rest.empty()) {
      std::cout << kUsage;
    } else if (rest.size() == 1 && rest[0] == "run") {
      std::cout << run_command().options;
    } else if (rest.size() == 1 && rest[0] == "compare") {
      std::cout << compare_command().options;
    } else if (rest.size() == 1 && rest[0] == "validate") {
      std::cout << validate_command().options;
    } else {
      std::cerr << "filosim: no help on '" << rest[0]
                << "': the commands are run, compare and validate\n";
      return kBadInput;
    }
    return kOk;
  }
  if (command == "run") return run(rest);
  if (command == "compare") return compare(rest);
  if (command == "validate") return validate(rest);
  std::cerr << "filosim: unknown command '" << command << "'\n\n" << kUsage;
  return kBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  filosim::install_interrupt_handler();
  try {
    return dispatch(argc, argv);
  } catch (const po::error& e) {
    std::cerr << "filosim: " << e.what() << " (see filosim help)\n";
    return kBadInput;
  } catch (const filosim::InputError& e) {
    for (const auto& d : e.diagnostics()) {
      std::cerr << "filosim: error: " << filosim::format_diagnostic(d) << "\n";
    }
    return kBadInput;
  } catch (const filosim::Interrupted& e) {
    std::cerr << "filosim: interrupted (" << e.signal_name() << ")\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "filosim: error: " << e.what() << "\n";
    return kRuntimeFailure;
  }
}
