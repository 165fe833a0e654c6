! The fused pair loop for each set of switched-on terms, for the current ENERGY (0/1) and
! WITH_VISCOSITY (0/1), under the names SET_PLAIN, SET_AV, SET_MOLTENI, SET_AV_MOLTENI,
! SET_ANTUONO and SET_AV_ANTUONO (sph_rates_set_names.inc). Included four times by
! sph_rates_kernel_passes.inc.

#define WITH_AV 0
#define DIFFUSION_FORM 0
#define RATES_NAME SET_PLAIN
#include "sph_rates_loop.inc"
#undef RATES_NAME
#undef WITH_AV
#undef DIFFUSION_FORM
#define WITH_AV 1
#define DIFFUSION_FORM 0
#define RATES_NAME SET_AV
#include "sph_rates_loop.inc"
#undef RATES_NAME
#undef WITH_AV
#undef DIFFUSION_FORM
#define DIFFUSION_FORM 1
#define WITH_AV 0
#define RATES_NAME SET_MOLTENI
#include "sph_rates_loop.inc"
#undef RATES_NAME
#undef WITH_AV
#define WITH_AV 1
#define RATES_NAME SET_AV_MOLTENI
#include "sph_rates_loop.inc"
#undef RATES_NAME
#undef WITH_AV
#undef DIFFUSION_FORM
#define DIFFUSION_FORM 2
#define WITH_AV 0
#define RATES_NAME SET_ANTUONO
#include "sph_rates_loop.inc"
#undef RATES_NAME
#undef WITH_AV
#define WITH_AV 1
#define RATES_NAME SET_AV_ANTUONO
#include "sph_rates_loop.inc"
#undef RATES_NAME
#undef WITH_AV
#undef DIFFUSION_FORM
