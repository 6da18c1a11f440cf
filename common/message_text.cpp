#include "common/message_text.h"

namespace forkbench {

std::string clipForMessage(const std::string& text) {
    if (text.size() <= kQuotedValueLimit) return text;
    const std::string ellipsis = "...";
    std::size_t end = kQuotedValueLimit - ellipsis.size();
    // Back up over UTF-8 continuation bytes (10xxxxxx) to the start of a character.
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    return text.substr(0, end) + ellipsis;
}

std::string quoteForMessage(const std::string& text) { return "\"" + clipForMessage(text) + "\""; }

std::string asCsvCell(std::string text) {
    for (char& c : text)
        if (c == ',' || c == '\n' || c == '\r') c = ';';
    return text;
}

std::string joinForMessage(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

}  // namespace forkbench
