#pragma once
// A replay's frames as a video through OpenCV's VideoWriter (MPEG-4 part 2,
// fourcc mp4v: what Debian's OpenCV writes without extra codecs), written to
// a hidden temporary beside the target and renamed over it when finished.
#include <memory>
#include <string>

#include "scene/image.h"

namespace cv {
class VideoWriter;
}

namespace dovetail {

class SessionVideo {
public:
    // Throws InputError naming `path` when the writer cannot open.
    SessionVideo(const std::string& path, double framesPerSecond, int width, int height);
    ~SessionVideo();  // an unfinished video's temporary is removed
    // Throws InputError when the frame's size is not the video's.
    void add(const Image& frame);
    // Closes the video and renames it into place.
    void finish();

private:
    std::string path_, temporary_;
    int width_, height_;
    std::unique_ptr<cv::VideoWriter> writer_;
};

// Frames a video file holds as OpenCV decodes them (counted by reading each),
// -1 when it does not open.
int videoFrameCount(const std::string& path);

}  // namespace dovetail
