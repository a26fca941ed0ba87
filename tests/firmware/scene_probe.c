/* SPDX-License-Identifier: Apache-2.0 */
/* scene_probe.c: returns a digest of the scene image gfx3d_scene() gives
 * (99 for none), read field by field: host and RV32 builds must return the
 * same number, which checks the platform's RV32 layout of the image. */
#include "gfx3d.h"
#include "gfx3d_scene.h"

static u32 mix(u32 h, u32 v) { return h * 31U + v; }

int main(void) {
  const struct gfx3d_scene_image* s = gfx3d_scene();
  u32 h = 17U, o, f, k;
  if (s == NULL) return 99;
  h = mix(h, s->frame_count);
  h = mix(h, s->object_count);
  h = mix(h, s->line2d_count);
  h = mix(h, s->line_strip);
  h = mix(h, s->normalize);
  for (o = 0; o < s->object_count; ++o) {
    const struct gfx3d_object* ob = &s->objects[o];
    h = mix(h, ob->vertex_count);
    h = mix(h, ob->edge_count);
    h = mix(h, ob->strip_count);
    if (ob->vertex_count > 0U) h = mix(h, gfx3d_float_bits(ob->positions[3U * ob->vertex_count - 1U]));
    if (ob->edge_count > 0U) h = mix(h, ob->edges[2U * ob->edge_count - 1U]);
    if (ob->strip_count > 0U) h = mix(h, ob->strip_indices[ob->strip_starts[ob->strip_count] - 1U]);
  }
  for (f = 0; f < s->frame_count; ++f) {
    const struct gfx3d_frame_params* fp = &s->frames[f];
    for (k = 0; k < 16U; ++k) h = mix(h, gfx3d_float_bits(fp->view[k / 4U][k % 4U]) ^ gfx3d_float_bits(fp->screen[k / 4U][k % 4U]));
    h = mix(h, fp->background ^ fp->color_2d ^ fp->clip_volume ^ gfx3d_float_bits(fp->clip_zmin));
    for (o = 0; o < s->object_count; ++o) h = mix(h, fp->objects[o].color ^ gfx3d_float_bits(fp->objects[o].world[0][3]));
  }
  if (s->line2d_count > 0U) h = mix(h, gfx3d_float_bits(s->lines_2d[4U * s->line2d_count - 1U]));
  return (int)((h & 0x3fffffffU) | 0x100U); /* never 0 or 99 */
}
