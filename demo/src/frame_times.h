#pragma once
// Frame times for the overlay's graph and the scripted report.

#include <cstddef>
#include <vector>

namespace freecut::demo {

struct FrameTimes {
    std::vector<double> all;      ///< every frame's milliseconds, in order
    std::size_t graphSize = 240;  ///< frames the overlay graph shows
};

void recordFrame(FrameTimes& times, double ms);
/// Median and maximum of every recorded frame; 0 when none.
[[nodiscard]] double medianMs(const FrameTimes& times);
[[nodiscard]] double maxMs(const FrameTimes& times);
/// The last graphSize frames (fewer at the start), as floats for ImGui::PlotLines.
[[nodiscard]] std::vector<float> graphWindow(const FrameTimes& times);

}  // namespace freecut::demo
