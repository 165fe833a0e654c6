! Clears the names of sph_rates_set_names.inc.
#undef SET_PLAIN
#undef SET_AV
#undef SET_MOLTENI
#undef SET_AV_MOLTENI
#undef SET_ANTUONO
#undef SET_AV_ANTUONO
