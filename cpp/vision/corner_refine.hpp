#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "leader_follower/vision/camera_model.hpp"

namespace leader_follower {
namespace vision {

// Moves each corner of a marker's black square to the intersection of its two edges, each
// edge a line fitted to sub-pixel edge points (gradient centroids across the edge, within half
// a module). With a camera the lines are fitted in undistorted coordinates, where they are
// straight. Corners stay put where an edge has too little contrast.
void refineCornersByEdges(const cv::Mat& grey, int modules, const PinholeCamera* camera,
                          std::vector<cv::Point2f>* corners);

}  // namespace vision
}  // namespace leader_follower
