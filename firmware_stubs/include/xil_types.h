/* SPDX-License-Identifier: Apache-2.0 */
/* xil_types.h: the basic types of the Xilinx standalone BSP (the subset the
 * gfx3d driver uses), for both HAL back ends. C99, freestanding. */
#ifndef XIL_TYPES_H
#define XIL_TYPES_H

#include <stddef.h>
#include <stdint.h>

typedef uint8_t u8;
typedef uint16_t u16;
typedef uint32_t u32;
typedef uint64_t u64;
typedef int8_t s8;
typedef int16_t s16;
typedef int32_t s32;
typedef int64_t s64;

/* An address as the processor sees it (32 bits on the MicroBlaze, the host's
 * pointer width on the virtual platform). */
typedef uintptr_t UINTPTR;
typedef intptr_t INTPTR;

#ifndef TRUE
#define TRUE 1U
#endif
#ifndef FALSE
#define FALSE 0U
#endif

#endif /* XIL_TYPES_H */
