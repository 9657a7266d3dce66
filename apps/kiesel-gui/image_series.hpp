#pragma once
// Image-series export (docs/gui.md, View panel): which saved frames an export between two times
// renders, the numbered file names, and the ffmpeg command line that makes a video of them.
#include <cstddef>
#include <string>
#include <vector>

namespace kiesel::gui {

// The indices of the saved frames with t0 <= time <= t1, every `every`-th of them (the first
// always; `every` < 1 counts as 1), in time order.
std::vector<std::size_t> series_frames(const std::vector<double>& times, double t0, double t1, int every);

// The n-th image of a series: frame_00000.png, frame_00001.png, ... (numbered from 0 without gaps,
// whichever frames they show, as ffmpeg's image2 input wants).
std::string series_file_name(std::size_t n);

// ffmpeg's arguments (without the program) for an H.264 video of the series in `dir` at `fps`
// images a second: `-y -framerate FPS -i DIR/frame_%05d.png -vf pad=... -c:v libx264 -pix_fmt
// yuv420p VIDEO`. The pad makes width and height even (yuv420p needs both even) with one line of
// background at most.
std::vector<std::string> ffmpeg_arguments(const std::string& dir, double fps, const std::string& video);

}  // namespace kiesel::gui
