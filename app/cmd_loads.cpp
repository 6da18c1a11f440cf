#include "app/cli_options.h"
#include "app/commands.h"
#include "loads/loads_command.h"

#include <iostream>
#include <memory>

namespace forkbench::app {

void addLoadsCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<LoadsCommandArguments>();
    CLI::App* cmd = root.add_subcommand(
        "loads",
        "Durability post-processing of a CSV in the data layout (loads.csv, channels.csv or a measured run):\n"
        "turning points behind a hysteresis gate, ASTM E1049-85 three-point rainflow count, range-mean\n"
        "matrix, level crossings, peak table, damage-equivalent loads DEL = (sum n_i S_i^m / n_eq)^(1/m)\n"
        "and, with --basquin, Miner damage sum n_i / N(S_i) with N(S) = N_REF (S/S_REF)^-K.\n"
        "S is always the cycle range (peak to valley), never the amplitude. Writes rainflow.csv, del.csv,\n"
        "peaks.csv, range_mean.csv, level_crossings.csv, damage.csv (with --basquin) and\n"
        "<input stem>.rsp (RPC III, with --rpc) to --out.");
    cmd->add_option("--input", args->input, "CSV file: time_s first, then one column per channel")
        ->required();
    addOutFolderOption(*cmd, args->out);
    CLI::Option* channels =
        cmd->add_option("--channels", args->channels, "channels to process, comma separated (default: all)");
    cmd->add_option("--sn-exponents", args->snExponents, "S-N exponents m of the DELs, comma separated")
        ->capture_default_str();
    cmd->add_option("--n-eq", args->equivalentCycles, "equivalent cycle count n_eq of the DELs")
        ->capture_default_str();
    cmd->add_option("--hysteresis", args->hysteresis,
                    "gate width h in the channel's unit, or P% of each channel's range; excursions of range "
                    "<= h are removed (0: every reversal counts)")
        ->capture_default_str();
    CLI::Option* basquin = cmd->add_option(
        "--basquin", args->basquin,
        "S_REF,N_REF,K: Basquin line through (S_REF range, N_REF cycles) with exponent K; writes damage.csv");
    cmd->add_option("--residue", args->residue,
                    "residue treatment: half (each residue range counts one half cycle, ASTM E1049 5.4.4) or "
                    "repeated (the record is one block of a repeated history: the residue, joined to itself, "
                    "closes into full cycles, ASTM E1049 5.4.5)")
        ->capture_default_str();
    cmd->add_option("--bins", args->bins, "bins per axis of the range-mean matrix")->capture_default_str();
    cmd->add_option("--levels", args->levels, "levels of the level-crossing count, centred in equal bins "
                                              "over each channel's range")
        ->capture_default_str();
    cmd->add_option("--peaks", args->peaks, "rows per kind in peaks.csv: the global max (min), then the next "
                                            "highest (lowest) turning points")
        ->capture_default_str();
    cmd->add_flag("--rpc", args->rpc, "also write the chosen channels as <input stem>.rsp (RPC III, float32)");
    cmd->callback([args, channels, basquin, &action]() {
        args->channelsGiven = channels->count() > 0;
        args->basquinGiven = basquin->count() > 0;
        action = [args]() {
            std::cout << runLoadsCommand(*args) << "\n";
            return 0;
        };
    });
}

}  // namespace forkbench::app
