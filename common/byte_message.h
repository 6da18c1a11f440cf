#pragma once
/// A message between processes as bytes: numbers in the machine's own representation (the
/// ranks of one MPI job run the same executable on the same architecture), so a double
/// arrives bit for bit and a remote result is the same as a local one; strings and vectors
/// with their length first. The reader checks every length against what is left.
#include "common/errors.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace forkbench {

class ByteWriter {
public:
    template <class T>
    ByteWriter& put(T value) {
        static_assert(std::is_arithmetic_v<T>, "numbers only; strings and vectors have their own put");
        const std::size_t at = bytes_.size();
        bytes_.resize(at + sizeof value);
        std::memcpy(bytes_.data() + at, &value, sizeof value);
        return *this;
    }
    ByteWriter& put(const std::string& text) {
        put(static_cast<std::uint64_t>(text.size()));
        bytes_ += text;
        return *this;
    }
    ByteWriter& put(const std::vector<double>& values) {
        put(static_cast<std::uint64_t>(values.size()));
        for (double v : values) put(v);
        return *this;
    }
    const std::string& bytes() const { return bytes_; }
    std::string release() { return std::move(bytes_); }

private:
    std::string bytes_;
};

class ByteReader {
public:
    /// `what` names the message in errors.
    ByteReader(const std::string& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

    template <class T>
    T get() {
        static_assert(std::is_arithmetic_v<T>, "numbers only");
        T value;
        need(sizeof value);
        std::memcpy(&value, bytes_.data() + at_, sizeof value);
        at_ += sizeof value;
        return value;
    }
    std::string getString() {
        const std::size_t n = length(1);
        std::string text = bytes_.substr(at_, n);
        at_ += n;
        return text;
    }
    std::vector<double> getDoubles() {
        const std::size_t n = length(sizeof(double));
        std::vector<double> values(n);
        for (double& v : values) v = get<double>();
        return values;
    }
    bool atEnd() const { return at_ == bytes_.size(); }

private:
    std::size_t length(std::size_t elementSize) {
        const auto n = get<std::uint64_t>();
        if (n > (bytes_.size() - at_) / elementSize) fail();
        return static_cast<std::size_t>(n);
    }
    void need(std::size_t n) const {
        if (bytes_.size() - at_ < n) fail();
    }
    [[noreturn]] void fail() const { throw ComputationError(what_ + ": the message ends early (" + std::to_string(bytes_.size()) + " bytes)"); }

    const std::string& bytes_;
    std::string what_;
    std::size_t at_ = 0;
};

}  // namespace forkbench
