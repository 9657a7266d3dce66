#include "image_series.hpp"

#include <cstdio>

namespace kiesel::gui {

std::vector<std::size_t> series_frames(const std::vector<double>& times, double t0, double t1, int every) {
    if (every < 1) every = 1;
    std::vector<std::size_t> out;
    std::size_t in_range = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (!(times[k] >= t0 && times[k] <= t1)) continue;
        if (in_range++ % std::size_t(every) == 0) out.push_back(k);
    }
    return out;
}

std::string series_file_name(std::size_t n) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", n);
    return name;
}

std::vector<std::string> ffmpeg_arguments(const std::string& dir, double fps, const std::string& video) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", fps > 0 ? fps : 25.0);
    return {"-y",
            "-loglevel",
            "error",
            "-framerate",
            rate,
            "-i",
            dir + "/frame_%05d.png",
            "-vf",
            "pad=ceil(iw/2)*2:ceil(ih/2)*2",
            "-c:v",
            "libx264",
            "-pix_fmt",
            "yuv420p",
            video};
}

}  // namespace kiesel::gui
