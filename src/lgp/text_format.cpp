// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Reading and writing the program text format: "src1 src2 op dst" lines and a layout header.

#include "lgp/text_format.hpp"

#include "lgp/errors.hpp"
#include "lgp/validate.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

namespace strider::lgp {

namespace {

constexpr std::string_view whitespace = " \t\r\v\f";
constexpr std::array<const char*, 4> field_names = {"src1", "src2", "op", "dst"};

std::string_view trim(std::string_view s) {
    const std::size_t first = s.find_first_not_of(whitespace);
    if (first == std::string_view::npos) {
        return {};
    }
    const std::size_t last = s.find_last_not_of(whitespace);
    return s.substr(first, last - first + 1);
}

struct CloseFile {
    void operator()(std::FILE* file) const { std::fclose(file); }
};

[[noreturn]] void fail(std::string_view source, int line, const std::string& what) {
    throw ProgramError(std::string(source) + ":" + std::to_string(line) + ": " + what);
}

// The layout named by a comment "layout: NAME" (the text after '#'), or nullopt
// when the comment is an ordinary one. Whitespace around each part is allowed.
std::optional<std::string_view> header_name(std::string_view comment, std::string_view source,
                                            int line) {
    constexpr std::string_view keyword = "layout";
    std::string_view rest = trim(comment);
    if (!rest.starts_with(keyword)) {
        return std::nullopt;
    }
    rest = trim(rest.substr(keyword.size()));
    if (!rest.starts_with(':')) {
        return std::nullopt; // e.g. "# layout notes" or "# layouts"
    }
    const std::string_view name = trim(rest.substr(1));
    if (name.empty()) {
        fail(source, line, "layout header names no layout (layouts: " + layout_choices() + ")");
    }
    if (name.find_first_of(whitespace) != std::string_view::npos) {
        fail(source, line, "layout header must name one layout, found '" + std::string(name) + "'");
    }
    return name;
}

// One field of an instruction: a plain decimal integer 0…255, nothing else
// (no sign, no fraction, no trailing characters).
std::uint8_t parse_field(std::string_view token, int field, std::string_view source, int line) {
    unsigned value = 0;
    const char* const end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, value);
    const std::string name = field_names[static_cast<std::size_t>(field)];
    if (ptr != end || (ec != std::errc{} && ec != std::errc::result_out_of_range)) {
        fail(source, line, name + " '" + std::string(token) + "' is not a decimal integer 0…255");
    }
    if (ec == std::errc::result_out_of_range || value > 255) {
        fail(source, line, name + " " + std::string(token) + " is out of range 0…255");
    }
    return static_cast<std::uint8_t>(value);
}

// The instruction on a line whose comment has been cut off, or nullopt for a blank line.
std::optional<Instruction> parse_instruction(std::string_view code, std::string_view source,
                                             int line) {
    std::array<std::string_view, 4> tokens;
    std::size_t found = 0;
    std::size_t pos = code.find_first_not_of(whitespace);
    while (pos != std::string_view::npos) {
        std::size_t stop = code.find_first_of(whitespace, pos);
        if (stop == std::string_view::npos) {
            stop = code.size();
        }
        if (found < tokens.size()) {
            tokens[found] = code.substr(pos, stop - pos);
        }
        ++found;
        pos = code.find_first_not_of(whitespace, stop);
    }
    if (found == 0) {
        return std::nullopt;
    }
    if (found != tokens.size()) {
        fail(source, line,
             "expected 4 integers (src1 src2 op dst), found " + std::to_string(found));
    }
    return Instruction{
        parse_field(tokens[0], 0, source, line), parse_field(tokens[1], 1, source, line),
        parse_field(tokens[2], 2, source, line), parse_field(tokens[3], 3, source, line)};
}

} // namespace

ProgramText parse_program_text(std::string_view text, std::string_view source) {
    ProgramText result;
    int header_line = 0;
    int line = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t stop = text.find('\n', start);
        if (stop == std::string_view::npos) {
            stop = text.size();
        }
        const std::string_view content = text.substr(start, stop - start);
        start = stop + 1;
        ++line;

        const std::size_t hash = content.find('#');
        const std::string_view code = content.substr(0, std::min(hash, content.size()));
        if (hash != std::string_view::npos && trim(code).empty()) {
            // A whole-line comment: the only place a layout header may stand.
            if (const auto name = header_name(content.substr(hash + 1), source, line)) {
                if (header_line != 0) {
                    fail(source, line,
                         "second layout header (the first is on line " +
                             std::to_string(header_line) + ")");
                }
                header_line = line;
                result.layout = std::string(*name);
            }
            continue;
        }
        if (const auto ins = parse_instruction(code, source, line)) {
            result.program.push_back(*ins);
            result.lines.push_back(line);
        }
    }
    return result;
}

LoadedProgram load_program_text(std::string_view text, std::string_view source,
                                std::string_view layout_name, std::string_view fallback_layout) {
    const ProgramText parsed = parse_program_text(text, source);
    const std::string where(source);

    const RegisterLayout* layout = nullptr;
    if (!layout_name.empty()) {
        if (!parsed.layout.empty() && parsed.layout != layout_name) {
            throw ProgramError(where + ": header says layout " + parsed.layout + " but --layout " +
                               std::string(layout_name) + " was given");
        }
        layout = &layout_by_name(layout_name);
    } else if (!parsed.layout.empty()) {
        try {
            layout = &layout_by_name(parsed.layout);
        } catch (const LayoutError& e) {
            // The name came from the file, so say which file.
            throw LayoutError(where + ": " + e.what());
        }
    } else if (!fallback_layout.empty()) {
        layout = &layout_by_name(fallback_layout);
    } else {
        throw ProgramError(where + ": no layout: add a '# layout: ode' header or pass --layout " +
                           "(layouts: " + layout_choices() + ")");
    }

    for (std::size_t i = 0; i < parsed.program.size(); ++i) {
        if (const std::string e = instruction_error(parsed.program[i], *layout); !e.empty()) {
            fail(source, parsed.lines[i], "instruction " + std::to_string(i + 1) + ": " + e);
        }
    }
    return {parsed.program, layout};
}

LoadedProgram load_program_file(const std::filesystem::path& path, std::string_view layout_name,
                                std::string_view fallback_layout) {
    const std::string name = path.string();
    const auto cannot_read = [&](const std::string& reason) {
        return ProgramError("cannot read " + name + ": " + reason);
    };
    // fopen() accepts a directory on Linux and only reading fails; say it plainly.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw cannot_read("is a directory");
    }
    const std::unique_ptr<std::FILE, CloseFile> file(std::fopen(name.c_str(), "rb"));
    if (!file) {
        throw cannot_read(std::generic_category().message(errno));
    }
    std::string text;
    std::array<char, 1 << 16> buffer;
    while (const std::size_t got = std::fread(buffer.data(), 1, buffer.size(), file.get())) {
        text.append(buffer.data(), got);
    }
    if (std::ferror(file.get())) {
        throw cannot_read(std::generic_category().message(errno));
    }
    return load_program_text(text, name, layout_name, fallback_layout);
}

std::string format_program_text(const Program& program, const RegisterLayout& layout) {
    std::string text = "# strider program\n# layout: " + layout.name + "\n";
    for (const Instruction& ins : program) {
        text += std::to_string(ins.src1) + ' ' + std::to_string(ins.src2) + ' ' +
                std::to_string(ins.op) + ' ' + std::to_string(ins.dst) + '\n';
    }
    return text;
}

} // namespace strider::lgp
