#pragma once
// Private to kiesel_io: a thin RAII layer over the HDF5 C API shared by the
// results writer and reader. Never include this from a public header (it
// pulls in hdf5.h, which kiesel_io links PRIVATE).
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace kiesel::io::detail {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);

    Handle() = default;
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, H5I_INVALID_HID);
            closer_ = o.closer_;
        }
        return *this;
    }
    ~Handle() { reset(); }

    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    // Closes now and reports whether closing succeeded (a file close is where
    // HDF5 writes its last metadata, so the caller may want to know).
    bool reset() {
        bool ok = true;
        if (id_ >= 0 && closer_) ok = closer_(id_) >= 0;
        id_ = H5I_INVALID_HID;
        return ok;
    }

private:
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

inline Handle file_handle(hid_t id) { return {id, &H5Fclose}; }
inline Handle group_handle(hid_t id) { return {id, &H5Gclose}; }
inline Handle dataset_handle(hid_t id) { return {id, &H5Dclose}; }
inline Handle space_handle(hid_t id) { return {id, &H5Sclose}; }
inline Handle type_handle(hid_t id) { return {id, &H5Tclose}; }
inline Handle attribute_handle(hid_t id) { return {id, &H5Aclose}; }
inline Handle plist_handle(hid_t id) { return {id, &H5Pclose}; }

// Silences HDF5's automatic error-stack printing while alive: we turn
// failures into exceptions with our own messages instead of stderr noise.
class ErrorSilencer {
public:
    ErrorSilencer() {
        H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ErrorSilencer(const ErrorSilencer&) = delete;
    ErrorSilencer& operator=(const ErrorSilencer&) = delete;
    ~ErrorSilencer() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
};

// The most specific message on the current HDF5 error stack (e.g. the
// operating system's reason for a failed open), or "" when it is empty.
inline std::string last_error_message() {
    std::string message;
    auto walker = [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        auto* s = static_cast<std::string*>(out);
        if (s->empty() && e->desc) *s = e->desc;
        return 0;
    };
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walker, &message);
    return message;
}

inline bool link_exists(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }

}  // namespace kiesel::io::detail
