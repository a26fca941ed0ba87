# SPDX-License-Identifier: Apache-2.0
gfx_add_test(frame_buffer_test SOURCES frame_buffer_test.cpp LIBS gfx_frame_buffer)
