#pragma once
/// `forkbench loads`: durability post-processing of a CSV in the data layout (a loads.csv,
/// a channels.csv or a measured run). The command line only collects the option texts;
/// everything else -- validation, processing, writing -- is here so tests call it directly.
///
/// Order of work, so that an error leaves no partial output: every option is parsed and
/// checked, the CSV is read, the channels are looked up, all results (and the RPC III bytes)
/// are computed in memory, and only then are the files written, each atomically.
#include "loads/durability_analysis.h"

#include <string>
#include <vector>

namespace forkbench {

/// The option values as typed on the command line; defaults as in docs/interface.md.
struct LoadsCommandArguments {
    std::string input;                 ///< --input CSV
    std::string out = "forkbench-out/loads";
    std::string channels;              ///< --channels A,B,...; empty: all channels
    bool channelsGiven = false;
    std::string snExponents = "3,5,10";
    std::string equivalentCycles = "1e6";
    std::string hysteresis = "0";      ///< absolute, or "P%" of each channel's range
    std::string basquin;               ///< S_REF,N_REF,K
    bool basquinGiven = false;
    std::string residue = "half";
    std::string bins = "32";
    std::string levels = "64";
    std::string peaks = "1";
    bool rpc = false;
};

/// The settings of the processing chain from the option texts.
/// @throws InputError naming the option and quoting the bad value.
DurabilitySettings parseDurabilitySettings(const LoadsCommandArguments& arguments);

/// The channel names of --channels: comma separated, surrounding blanks ignored.
/// @throws InputError for an empty name or a name given twice.
std::vector<std::string> parseChannelList(const std::string& text);

/// Runs the command; returns the one-line summary for stdout.
/// @throws InputError (exit 2) naming the file, option or channel and the value.
std::string runLoadsCommand(const LoadsCommandArguments& arguments);

}  // namespace forkbench
