// pdimpact command line: run, check, help.
#include <Kokkos_Core.hpp>
#include <Teuchos_GlobalMPISession.hpp>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "pdimpact/core/error.hpp"
#include "pdimpact/core/version.hpp"
#include "pdimpact/driver/ballistic_limit.hpp"
#include "pdimpact/driver/deck_schema.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/input/deck.hpp"
#include "pdimpact/input/deck_report.hpp"
#include "pdimpact/parallel/comm.hpp"

namespace {

const char* kUsage =
    "usage: pdimpact <command> [deck.xml] [--output DIR]\n"
    "  run   deck.xml   run the simulation the deck describes\n"
    "  check deck.xml   validate the deck; print the derived values and every parameter\n"
    "                   (defaults marked *)\n"
    "  v50   deck.xml   shots that bracket the ballistic limit (deck's Ballistic Limit list)\n"
    "  plot  DIR        make the plots of a finished run or v50 series again (in DIR),\n"
    "                   in the deck's units or --units us / si\n"
    "  help             print the reference of every deck parameter (Markdown)\n"
    "  --version        print the version and the git commit it was built from\n"
    "  --output DIR     write output to DIR instead of the deck's Output/Directory\n"
    "  --restart FILE   run: go on from a checkpoint.h5 of the same deck (Output/Checkpoint\n"
    "                   Interval); write the output elsewhere (--output)\n"
    "  --resume         v50: take the shots an interrupted series left in the output\n"
    "                   directory's shots.csv instead of running them again\n"
    "  --report         v50: run no shot; write v50.txt and the plots from the shots the\n"
    "                   output directory's series has finished (a series stopped part way)\n"
    "  --groups K       v50 under MPI: K groups of ranks run the ensemble's shots at once\n"
    "  --xml            check: print the fully defaulted deck as Teuchos XML instead\n"
    "  --set P=V        set the deck parameter at path P to V, e.g.\n"
    "                   --set \"Impactor/Velocity=0 0 -350 ft/s\" (repeatable; checked like\n"
    "                   the deck)\n"
    "Threads: OMP_NUM_THREADS (or --kokkos-threads=N).\n";

/// The shell command that runs the plot script (scripts/plot_v50.py) on a run or series.
std::string plot_script_command(const std::string& dir) {
  return std::string(PDIMPACT_PYTHON) + " " + PDIMPACT_PLOT_V50 + " '" + dir + "'";
}

/// Plots of a V50 series with the post-processing script, when Python with matplotlib is there.
int plot_ballistic_limit(const std::string& dir) {
  const std::string command = plot_script_command(dir);
  if (std::system(command.c_str()) != 0) {
    std::cerr << "note: plots not made (" << command << " failed); the tables are complete\n";
  }
  return 0;
}

/// `pdimpact plot DIR [--units us|si]`: the plots of a finished run or series, made again.
int plot_command(int argc, char* argv[]) {
  if (argc < 3 || !std::strncmp(argv[2], "--", 2)) {
    std::cerr << "pdimpact plot: give the directory of a run or of a v50 series\n" << kUsage;
    return 2;
  }
  std::string command = plot_script_command(argv[2]);
  for (int a = 3; a < argc; ++a) {
    const bool units = !std::strcmp(argv[a], "--units") && a + 1 < argc &&
                       (!std::strcmp(argv[a + 1], "us") || !std::strcmp(argv[a + 1], "si"));
    if (!units) {
      std::cerr << "pdimpact plot: unknown option '" << argv[a]
                << "' (the only option: --units us or --units si)\n";
      return 2;
    }
    command += std::string(" --units ") + argv[++a];
  }
  return std::system(command.c_str()) == 0 ? 0 : 1;
}

/// An error's exit status and message: 1 for a deck, 3 for a run, 4 for anything else.
std::pair<int, std::string> describe(const std::exception& e) {
  if (dynamic_cast<const pdimpact::InputError*>(&e)) return {1, std::string("error: ") + e.what()};
  if (dynamic_cast<const pdimpact::RunError*>(&e))
    return {3, std::string("run failed: ") + e.what()};
  return {4, std::string("internal error: ") + e.what()};
}

/// Runs `work` on every rank; where it throws on some, the lowest such rank prints its error
/// and every rank returns that error's exit status, so that all ranks end (0: no error).
template <class Work>
int on_all_ranks(Work&& work) {
  int code = 0;
  std::string message;
  try {
    work();
  } catch (const std::exception& e) {
    std::tie(code, message) = describe(e);
  }
  const int ranks = pdimpact::comm::size(), rank = pdimpact::comm::rank();
  const int first = pdimpact::comm::min(code ? rank : ranks);
  if (first == ranks) return 0;
  if (rank == first) {
    std::cerr << message;
    if (first > 0) std::cerr << " (on MPI rank " << first << " of " << ranks << ")";
    std::cerr << "\n";
  }
  return std::stoi(pdimpact::comm::broadcast(std::to_string(code), first));
}

using Overrides = std::vector<std::pair<std::string, std::string>>;

int run_command(const std::string& command, const std::string& deck_file,
                const std::string& output_directory, const std::string& restart,
                pdimpact::SeriesStart start, int groups, const Overrides& overrides, bool xml) {
  std::ostream quiet(nullptr);  // ranks other than 0 print nothing
  std::ostream& out = pdimpact::comm::root() ? std::cout : quiet;
  std::optional<pdimpact::input::Deck> deck;
  if (int code = on_all_ranks([&] {
        const auto schema = pdimpact::deck_schema();
        deck.emplace(pdimpact::input::Deck::load(deck_file, *schema));
        for (const auto& [path, value] : overrides) {
          deck.emplace(deck->with_override(path, value, *schema));
        }
      })) {
    return code;
  }
  if (command == "v50") {
    std::string dir = output_directory;
    if (dir.empty()) {
      dir = deck_file.substr(deck_file.find_last_of('/') + 1);
      dir = dir.substr(0, dir.rfind('.')) + "_v50";
    }
    pdimpact::run_ballistic_limit(*deck, dir, out, start, groups);
    return pdimpact::comm::root() ? plot_ballistic_limit(dir) : 0;
  }
  std::optional<pdimpact::Simulation> simulation;
  if (int code = on_all_ranks([&] {
        simulation.emplace(*deck);
        if (!output_directory.empty()) simulation->set_output_directory(output_directory);
        if (!restart.empty()) simulation->restore_checkpoint(restart);
      })) {
    return code;
  }
  if (command == "check") {
    if (int code = on_all_ranks([&] {
          const auto root = deck->root();
          if (root.has_sublist("Ballistic Limit")) {
            pdimpact::check_ballistic_limit_settings(root.sublist("Ballistic Limit"));
          }
        })) {
      return code;
    }
    if (xml) {
      out << deck->to_xml();
      return 0;
    }
    out << "Deck " << deck_file << " is valid.\n\n";
    simulation->find_step_without_contact();
    simulation->print_check(out);
    out << "\nParameters as run (* a default: not set by the deck; --xml for the XML):\n"
        << pdimpact::input::deck_report(deck->list());
    return 0;
  }
  simulation->run(out);
  return 0;
}

}  // namespace

int main(int argc, char* argv[]) {
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
    std::cout << "pdimpact " << pdimpact::version() << "\n";
    return 0;
  }
  if (argc < 2 || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help")) {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  if (command == "help") {
    std::cout << pdimpact::parameter_reference();
    return 0;
  }
  if (command == "plot") return plot_command(argc, argv);
  if (command != "run" && command != "check" && command != "v50") {
    std::cerr << "pdimpact: unknown command '" << command << "'\n" << kUsage;
    return 2;
  }
  if (argc < 3) {
    std::cerr << "pdimpact " << command << ": missing deck file\n" << kUsage;
    return 2;
  }
  std::string output_directory, restart;
  auto start = pdimpact::SeriesStart::Fresh;
  bool xml = false;
  int groups = 1;
  Overrides overrides;
  for (int a = 3; a < argc; ++a) {
    const bool takes_value = !std::strcmp(argv[a], "--output") ||
                             !std::strcmp(argv[a], "--restart") ||
                             !std::strcmp(argv[a], "--groups") || !std::strcmp(argv[a], "--set");
    if (takes_value && (a + 1 == argc || !std::strncmp(argv[a + 1], "--", 2))) {
      std::cerr << "pdimpact " << command << " " << argv[a] << ": give its value after it\n"
                << kUsage;
      return 2;
    }
    if (!std::strcmp(argv[a], "--output")) {
      output_directory = argv[++a];
    } else if (!std::strcmp(argv[a], "--restart") && command == "run") {
      restart = argv[++a];
    } else if (!std::strcmp(argv[a], "--set")) {
      const std::string assignment = argv[++a];
      const auto equals = assignment.find('=');
      if (equals == std::string::npos || equals == 0) {
        std::cerr << "pdimpact " << command << " --set: give Path/Name=value, e.g. --set "
                  << "\"Impactor/Velocity=0 0 -350 ft/s\" (got '" << assignment << "')\n";
        return 2;
      }
      overrides.emplace_back(assignment.substr(0, equals), assignment.substr(equals + 1));
    } else if (!std::strcmp(argv[a], "--xml") && command == "check") {
      xml = true;
    } else if (!std::strcmp(argv[a], "--resume") && command == "v50") {
      if (start == pdimpact::SeriesStart::Fresh) start = pdimpact::SeriesStart::Resume;
    } else if (!std::strcmp(argv[a], "--report") && command == "v50") {
      start = pdimpact::SeriesStart::Report;
    } else if (!std::strcmp(argv[a], "--groups") && command == "v50") {
      char* end = nullptr;
      const long k = std::strtol(argv[a + 1], &end, 10);
      if (*end != '\0' || k < 1 || k > 1 << 20) {
        std::cerr << "pdimpact v50 --groups: give a whole number of groups of MPI ranks, at "
                     "least 1\n";
        return 2;
      }
      groups = static_cast<int>(k);
      ++a;
    } else if (std::strncmp(argv[a], "--kokkos", 8) != 0) {
      std::cerr << "pdimpact " << command << ": unknown option '" << argv[a] << "'\n" << kUsage;
      return 2;
    }
  }
  if (!restart.empty() && !output_directory.empty()) {
    // The continued run first removes the files of its output directory: not the checkpoint.
    std::error_code ec;
    const auto from =
        std::filesystem::weakly_canonical(std::filesystem::absolute(restart).parent_path(), ec);
    const auto to =
        std::filesystem::weakly_canonical(std::filesystem::absolute(output_directory), ec);
    if (from == to) {
      std::cerr << "pdimpact run --restart: --output " << output_directory
                << " is the directory of the checkpoint; a run clears its output directory "
                   "first, so write the continued run elsewhere\n";
      return 2;
    }
  }
  if (!restart.empty() && output_directory.empty()) {
    std::cerr << "pdimpact run --restart: give --output DIR for the continued run, so that the "
                 "checkpointed run's output stays as it is\n";
    return 2;
  }
  // OpenMP would ignore a thread count it cannot read, with a note, and run on its default.
  if (const char* threads = std::getenv("OMP_NUM_THREADS")) {
    const std::string text = std::string(threads) + ",";
    bool counts = true;  // a comma-separated list (nested levels) of positive whole numbers
    for (std::size_t at = 0, comma; counts && (comma = text.find(',', at)) != std::string::npos;
         at = comma + 1) {
      const std::string count = text.substr(at, comma - at);
      counts = !count.empty() && count.size() <= 6 &&
               count.find_first_not_of("0123456789") == std::string::npos && std::stoi(count) > 0;
    }
    if (!counts) {
      std::cerr << "pdimpact: OMP_NUM_THREADS='" << threads
                << "' is not a thread count; give a positive whole number, e.g. "
                   "OMP_NUM_THREADS=2\n";
      return 2;
    }
  }
  // Where the user chose no thread binding, none: OpenMP threads then float like any process's
  // (two runs side by side share the cores), and Kokkos does not warn on every command.
  if (!std::getenv("OMP_PROC_BIND") && !std::getenv("OMP_PLACES")) {
    setenv("OMP_PROC_BIND", "false", 0);
  }
  Kokkos::ScopeGuard kokkos(argc, argv);
  // Past set-up, an error may strike one rank while the others wait for it in a collective
  // call: it ends them all (MPI_Abort) after printing.
  try {
    return run_command(command, argv[2], output_directory, restart, start, groups, overrides, xml);
  } catch (const std::exception& e) {
    const auto [code, message] = describe(e);
    std::cerr << message;
    if (pdimpact::comm::size() > 1) {
      std::cerr << " (on MPI rank " << pdimpact::comm::rank() << " of " << pdimpact::comm::size()
                << ")";
    }
    std::cerr << std::endl;
    pdimpact::comm::abort_all(code);
    return code;
  }
}
