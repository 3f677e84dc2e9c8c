#pragma once
// The viewer page's own script and style, compiled in from ompl_kino_ro/viewer/ by
// cmake/embed_text_files.cmake.

namespace ompl_kino_ro::cli::assets {

extern const char* const kCaptureErrorsJs;  ///< viewer/capture_errors.js: the page's first script
extern const char* const kVoxelMapJs;       ///< viewer/voxel_map.js: a voxel map's boxes, for viewer.js
extern const char* const kViewerJs;         ///< viewer/viewer.js: the 3-D tab
extern const char* const kViewerCss;        ///< viewer/viewer.css

}  // namespace ompl_kino_ro::cli::assets
