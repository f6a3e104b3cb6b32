// The 5x5 median filter of a 16-bit image, exactly cv::medianBlur(src, dst, 5) (BORDER_REPLICATE):
// the median of a window is one order statistic, so any correct selection gives the same value.
// This one sorts the 5 vertical values of every column once per row (shared by the 5 windows
// that contain the column), then runs a 120-comparator network (median5_network.inc) on 32
// (AVX-512) or 16 (AVX2) pixels at once, rows split over OpenCV's threads; OpenCV's own 16-bit
// 5x5 median runs a 25-input network on 16 pixels (AVX2) in one thread. Without AVX2 it calls
// cv::medianBlur.
#pragma once

#include <opencv2/core/mat.hpp>

namespace kittwin::vision {

/// dst = the 5x5 median of src (CV_16UC1, any size); dst is reused when it has src's size.
void MedianBlur5(const cv::Mat1w& src, cv::Mat1w& dst);

}  // namespace kittwin::vision
