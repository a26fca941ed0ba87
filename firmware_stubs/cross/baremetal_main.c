/* baremetal_main.c: the bare-metal firmware image: a cube scene linked in
 * and drawn by the example firmware (one frame). The matrices are given as
 * numbers (no maths library on the target): world = identity, view = the
 * camera 3 units back on +z, projection = Foley's normalisation of a 90
 * degree frustum (near 1, far 10) to the canonical perspective volume,
 * screen = the 320 x 240 viewport. */
#include "draw_scene.h"

static const float cube_positions[8 * 3] = {
    -1.0f, -1.0f, -1.0f, 1.0f, -1.0f, -1.0f, 1.0f, 1.0f, -1.0f, -1.0f, 1.0f, -1.0f,
    -1.0f, -1.0f, 1.0f,  1.0f, -1.0f, 1.0f,  1.0f, 1.0f, 1.0f,  -1.0f, 1.0f, 1.0f,
};

static const uint32_t cube_edges[12 * 2] = {
    0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7,
};

static const struct gfx3d_frame_params cube_frames[1] = {{
    {{1.0f, 0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 0.0f, 1.0f}},
    {{1.0f, 0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f, -3.0f}, {0.0f, 0.0f, 0.0f, 1.0f}},
    {{0.1f, 0.0f, 0.0f, 0.0f}, {0.0f, 0.1f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.1f, 0.0f}, {0.0f, 0.0f, 0.0f, 1.0f}},
    {{160.0f, 0.0f, 0.0f, 160.0f}, {0.0f, -120.0f, 0.0f, 120.0f}, {0.0f, 0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 0.0f, 1.0f}},
    GFX3D_RGB666(63, 63, 0),
    GFX3D_RGB666(0, 0, 16),
    GFX3D_CLIP_PERSPECTIVE,
    -0.1f,
    0U,   /* color_2d: no 2D lines */
    NULL, /* objects: the one object of the scene image */
}};

static const struct gfx3d_scene_image cube_scene = {
    1U, 8U, 12U, GFX3D_CONTROL_NORM_PROJECTION, cube_positions, cube_edges, cube_frames, 0U, NULL,
    0U, NULL, 0U, /* one object (above), line list */
};

int main(void) { return draw_scene_main(&cube_scene); }
