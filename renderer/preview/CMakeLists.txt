# Previews of a scene's animation: contact sheets, GIFs and videos through ffmpeg.
morphox_add_layer(morphox_preview SOURCES preview.cpp preview_subject.cpp video_pipe.cpp)
