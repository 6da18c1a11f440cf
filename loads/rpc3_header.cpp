#include "loads/rpc3_header.h"

#include "common/errors.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace forkbench {

namespace {
std::string field(const std::string& bytes, std::size_t offset, std::size_t width) {
    std::string s = bytes.substr(offset, width);
    const auto nul = s.find('\0');
    if (nul != std::string::npos) s.resize(nul);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\n' || s.back() == '\r')) s.pop_back();
    std::size_t lead = 0;
    while (lead < s.size() && s[lead] == ' ') ++lead;
    return s.substr(lead);
}

std::string keywordAt(const std::string& bytes, std::size_t offset) {
    std::string key = field(bytes, offset, Rpc3Header::kKeywordBytes);
    for (char& c : key) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return key;
}

std::string quote(const std::string& s) { return "\"" + s + "\""; }
}  // namespace

void Rpc3Header::set(const std::string& keyword, const std::string& value) {
    if (keyword.empty() || keyword.size() >= kKeywordBytes)
        throw InputError("RPC III keyword " + quote(keyword) + " must have 1 to " +
                         std::to_string(kKeywordBytes - 1) + " characters");
    if (value.size() >= kValueBytes)
        throw InputError("RPC III value of " + keyword + " has " + std::to_string(value.size()) +
                         " characters, at most " + std::to_string(kValueBytes - 1) + " fit: " + quote(value));
    if (has(keyword)) throw InputError("RPC III keyword " + keyword + " set twice");
    entries_.emplace_back(keyword, value);
}

bool Rpc3Header::has(const std::string& keyword) const {
    for (const auto& e : entries_)
        if (e.first == keyword) return true;
    return false;
}

const std::string& Rpc3Header::get(const std::string& keyword, const std::string& file) const {
    for (const auto& e : entries_)
        if (e.first == keyword) return e.second;
    throw InputError(file + ": RPC III header has no " + keyword + " entry");
}

long Rpc3Header::getInteger(const std::string& keyword, const std::string& file) const {
    const std::string& text = get(keyword, file);
    long value = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
        throw InputError(file + ": RPC III " + keyword + " is not an integer: " + quote(text));
    return value;
}

long Rpc3Header::getInteger(const std::string& keyword, long defaultValue, const std::string& file) const {
    return has(keyword) ? getInteger(keyword, file) : defaultValue;
}

double Rpc3Header::getNumber(const std::string& keyword, const std::string& file) const {
    const std::string& text = get(keyword, file);
    double value = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(value))
        throw InputError(file + ": RPC III " + keyword + " is not a finite number: " + quote(text));
    return value;
}

std::string Rpc3Header::encode() const {
    std::string out(blockCount() * kBlockBytes, '\0');
    for (std::size_t k = 0; k < entries_.size(); ++k) {
        const std::size_t at = k * kEntryBytes;
        out.replace(at, entries_[k].first.size(), entries_[k].first);
        out.replace(at + kKeywordBytes, entries_[k].second.size(), entries_[k].second);
    }
    return out;
}

Rpc3Header Rpc3Header::decode(const std::string& bytes, const std::string& file) {
    static const char* const leading[] = {"FORMAT", "NUM_HEADER_BLOCKS", "NUM_PARAMS"};
    if (bytes.size() < kBlockBytes)
        throw InputError(file + ": " + std::to_string(bytes.size()) +
                         " bytes, too short for an RPC III header block (512 bytes)");
    Rpc3Header h;
    for (std::size_t k = 0; k < 3; ++k) {
        const std::string key = keywordAt(bytes, k * kEntryBytes);
        if (key != leading[k])
            throw InputError(file + ": not an RPC III file: header entry " + std::to_string(k + 1) + " is " +
                             quote(key) + ", expected " + leading[k]);
        h.entries_.emplace_back(key, field(bytes, k * kEntryBytes + kKeywordBytes, kValueBytes));
    }
    const long blocks = h.getInteger("NUM_HEADER_BLOCKS", file);
    const long params = h.getInteger("NUM_PARAMS", file);
    // Compared as a block count: blocks x 512 can overflow and wrap into the file's size.
    if (blocks < 1 || static_cast<unsigned long>(blocks) > bytes.size() / kBlockBytes)
        throw InputError(file + ": RPC III NUM_HEADER_BLOCKS = " + std::to_string(blocks) + " does not fit the " +
                         std::to_string(bytes.size()) + "-byte file");
    if (params < 3 || static_cast<unsigned long>(params) > static_cast<unsigned long>(blocks) * 4)
        throw InputError(file + ": RPC III NUM_PARAMS = " + std::to_string(params) + " does not fit " +
                         std::to_string(blocks) + " header blocks (4 entries each)");
    for (long k = 3; k < params; ++k) {
        const std::size_t at = static_cast<std::size_t>(k) * kEntryBytes;
        const std::string key = keywordAt(bytes, at);
        if (key.empty()) continue;  // some writers leave blank entries in the last block
        if (h.has(key)) throw InputError(file + ": RPC III keyword " + key + " appears twice");
        h.entries_.emplace_back(key, field(bytes, at + kKeywordBytes, kValueBytes));
    }
    return h;
}

}  // namespace forkbench
