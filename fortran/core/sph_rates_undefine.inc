! Clears the names set for one kernel's instantiation of sph_rates_kernel_passes.inc.
#undef KERNEL_SHAPE
#undef KERNEL_GRADIENT_SHAPE
#undef KERNEL_SIGMA
#undef SUPPORT_FACTOR
#undef BOUNDARY_NAME
#undef GRADIENT_NAME
#undef DISPATCH_NAME
#undef RATES_PLAIN
#undef RATES_AV
#undef RATES_MOLTENI
#undef RATES_AV_MOLTENI
#undef RATES_ANTUONO
#undef RATES_AV_ANTUONO
