#include "kiesel/io/results/results_format.hpp"

#include <optional>
#include <string>

namespace kiesel::io::detail {

namespace {

std::string with_reason(std::string what) {
    const std::string why = last_error_message();
    return why.empty() ? what : what + ": " + why;
}

// A one-element attribute read as int64, or nullopt when it is missing or
// cannot be read (HDF5 converts no string to a number, so a string attribute,
// variable-length or not, is refused without its data being looked at).
std::optional<std::int64_t> int64_attribute(hid_t loc, const char* name) {
    if (H5Aexists(loc, name) <= 0) return std::nullopt;
    Handle a = attribute_handle(H5Aopen(loc, name, H5P_DEFAULT));
    if (!a.valid()) return std::nullopt;
    Handle space = space_handle(H5Aget_space(a.get()));
    if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1) return std::nullopt;
    std::int64_t v = 0;
    if (H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0) return std::nullopt;
    return v;
}

std::string older_format_message(std::int64_t version) {
    return "written by an older Kiesel (format " + std::to_string(version) + "); this build reads format " +
           std::to_string(kResultsFormatVersion);
}

}  // namespace

Handle fixed_string_type(std::size_t size) {
    Handle t = type_handle(H5Tcopy(H5T_C_S1));
    H5Tset_size(t.get(), size == 0 ? 1 : size);
    H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
    H5Tset_cset(t.get(), H5T_CSET_UTF8);
    return t;
}

std::string string_type_problem(hid_t type, hssize_t n) {
    if (H5Tget_class(type) != H5T_STRING) return "not a string";
    const htri_t variable = H5Tis_variable_str(type);
    if (variable < 0) return with_reason("cannot read the string type");
    if (variable > 0)
        return "a variable-length string, which a results file of format " + std::to_string(kResultsFormatVersion) +
               " never holds (not read: HDF5 1.10 reads damaged ones out of bounds)";
    const std::size_t size = H5Tget_size(type);
    if (size == 0) return "a string type of size 0";
    if (n < 0) return with_reason("cannot read the extent");
    if (size > kMaxStringBytes || static_cast<std::size_t>(n) > kMaxStringBytes / size)
        return std::to_string(n) + " string(s) of " + std::to_string(size) + " bytes, over the limit of " +
               std::to_string(kMaxStringBytes >> 20) + " MiB";
    return {};
}

FormatCheck check_format(hid_t file) {
    using Verdict = FormatCheck::Verdict;
    const htri_t has_format = H5Aexists(file, "format");
    if (has_format < 0)
        return {Verdict::Unreadable, "format", with_reason("cannot read the root group's attributes (damaged file?)")};
    if (has_format == 0) return {Verdict::NotCurrent, "format", "not a Kiesel results file (no 'format' attribute)"};
    Handle a = attribute_handle(H5Aopen(file, "format", H5P_DEFAULT));
    if (!a.valid()) return {Verdict::Unreadable, "format", with_reason("cannot open attribute")};
    Handle type = type_handle(H5Aget_type(a.get()));
    Handle space = space_handle(H5Aget_space(a.get()));
    if (!type.valid() || !space.valid()) return {Verdict::Unreadable, "format", with_reason("cannot read attribute")};
    const std::optional<std::int64_t> version = int64_attribute(file, "format_version");
    // Format 1 wrote every string variable-length: tell such a file by its
    // version alone, without reading its 'format'.
    if (version == 1) return {Verdict::NotCurrent, "format_version", older_format_message(1)};
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (const std::string problem = string_type_problem(type.get(), n); !problem.empty())
        return {Verdict::NotCurrent, "format", "not a Kiesel results file ('format' is " + problem + ")"};
    if (n != 1) return {Verdict::NotCurrent, "format", "not a Kiesel results file ('format' is not a single string)"};
    std::vector<std::string> format;
    if (!read_fixed_strings(
            type.get(), n, [&](hid_t mem, void* buf) { return H5Aread(a.get(), mem, buf); }, format))
        return {Verdict::Unreadable, "format", with_reason("cannot read attribute")};
    if (format.front() != kResultsFormat)
        return {Verdict::NotCurrent, "format", "not a Kiesel results file (format is '" + format.front() + "')"};
    if (!version) return {Verdict::Unreadable, "format_version", "missing or unreadable attribute"};
    if (*version < kResultsFormatVersion && *version >= 1)
        return {Verdict::NotCurrent, "format_version", older_format_message(*version)};
    if (*version != kResultsFormatVersion)
        return {Verdict::NotCurrent, "format_version",
                "unsupported version " + std::to_string(*version) + " (this build reads format " +
                    std::to_string(kResultsFormatVersion) + ")"};
    return {};
}

}  // namespace kiesel::io::detail
