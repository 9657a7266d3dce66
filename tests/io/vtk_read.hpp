#pragma once
// Reading back the VTK XML files of kiesel::io::export_vtk in tests (test_vtk.cpp,
// test_results_bonds.cpp): the text, its tags, attributes and the values of a binary DataArray
// (base64 with a UInt64 byte-count header).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace kiesel::testing {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

// Checks that every tag is closed in order; returns "" or the first problem.
inline std::string xml_problem(const std::string& xml) {
    std::vector<std::string> open;
    std::size_t pos = 0;
    while ((pos = xml.find('<', pos)) != std::string::npos) {
        const std::size_t end = xml.find('>', pos);
        if (end == std::string::npos) return "unterminated tag";
        const std::string tag = xml.substr(pos + 1, end - pos - 1);
        pos = end + 1;
        if (tag.empty()) return "empty tag";
        if (tag.front() == '?') continue;
        const bool closing = tag.front() == '/';
        const bool self_closing = tag.back() == '/';
        std::string name = tag.substr(closing ? 1 : 0);
        name = name.substr(0, name.find_first_of(" /\n"));
        if (closing) {
            if (open.empty() || open.back() != name) return "unexpected </" + name + ">";
            open.pop_back();
        } else if (!self_closing) {
            open.push_back(name);
        }
        // Text between tags may hold only base64 and whitespace.
        const std::size_t next = xml.find('<', pos);
        for (std::size_t i = pos; i < (next == std::string::npos ? xml.size() : next); ++i)
            if (!std::isalnum(static_cast<unsigned char>(xml[i])) && !std::strchr("+/= \n", xml[i]))
                return "stray character in text";
    }
    return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

inline std::string attribute(const std::string& xml, const std::string& name) {
    const std::string key = " " + name + "=\"";
    const std::size_t p = xml.find(key);
    if (p == std::string::npos) return "";
    const std::size_t b = p + key.size();
    return xml.substr(b, xml.find('"', b) - b);
}

// Decodes base64 group by group, so that separately padded blocks (header,
// then data) decode as one byte sequence, as VTK's reader does.
inline std::vector<unsigned char> base64_decode(const std::string& text) {
    auto sextet = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        return c == '+' ? 62 : (c == '/' ? 63 : -1);
    };
    std::vector<unsigned char> out;
    for (std::size_t i = 0; i + 4 <= text.size(); i += 4) {
        std::uint32_t v = 0;
        int bytes = 3;
        for (int j = 0; j < 4; ++j) {
            const char c = text[i + j];
            if (c == '=') --bytes;
            v = v << 6 | static_cast<std::uint32_t>(c == '=' ? 0 : sextet(c));
        }
        for (int j = 0; j < bytes; ++j) out.push_back(static_cast<unsigned char>(v >> (16 - 8 * j)));
    }
    return out;
}

// The values of the DataArray called `name`, after checking its UInt64 header.
template <class T>
inline std::vector<T> data_array(const std::string& xml, const std::string& name) {
    const std::size_t p = xml.find("Name=\"" + name + "\"");
    EXPECT_NE(p, std::string::npos) << name;
    if (p == std::string::npos) return {};
    const std::size_t b = xml.find('>', p) + 1;
    const std::vector<unsigned char> bytes = base64_decode(xml.substr(b, xml.find("</DataArray>", b) - b));
    std::uint64_t header = 0;
    EXPECT_GE(bytes.size(), sizeof header);
    std::memcpy(&header, bytes.data(), sizeof header);
    EXPECT_EQ(header + sizeof header, bytes.size()) << name;
    std::vector<T> values((bytes.size() - sizeof header) / sizeof(T));
    // An empty array has a null data(): memcpy must not see it (UBSan's nonnull check).
    if (!values.empty()) std::memcpy(values.data(), bytes.data() + sizeof header, values.size() * sizeof(T));
    return values;
}

}  // namespace kiesel::testing
