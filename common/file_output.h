#pragma once
/// Result files are written whole or not at all: content goes to "<path>.tmp", is flushed
/// and fsynced, then renamed over <path>. A crash never leaves a half-written result that
/// could be mistaken for a good one.
#include <nlohmann/json.hpp>

#include <string>

namespace forkbench {

/// Writes `content` to `path` atomically; creates parent folders. @throws InputError
/// (naming the path) when the folder cannot be created or the file not written.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Pretty JSON with a trailing newline, written atomically.
void writeJsonFile(const std::string& path, const nlohmann::json& value);

/// Makes a finished file durable under its final name: fsyncs `tmpPath`, then renames it
/// over `path`, so `path` is either the old file or the whole new one.
/// @throws InputError naming both paths when the rename fails.
void replaceFileDurably(const std::string& tmpPath, const std::string& path);

/// Appends one whole line and fsyncs, for logs that must survive SIGKILL (history.csv).
void appendLineDurably(const std::string& path, const std::string& line);

/// Creates a folder and its parents. @throws InputError naming the folder.
void makeDirectories(const std::string& path);

}  // namespace forkbench
