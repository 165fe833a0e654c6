! The call of the loop compiled for the scheme's diffusion form and artificial viscosity,
! among the loops named by sph_rates_set_names.inc; SET_ARGUMENTS: their arguments.
            select case (scheme%diffusion)
            case (DIFFUSION_MOLTENI)
                if (with_av) then
                    call SET_AV_MOLTENI(SET_ARGUMENTS)
                else
                    call SET_MOLTENI(SET_ARGUMENTS)
                end if
            case (DIFFUSION_ANTUONO)
                if (with_av) then
                    call SET_AV_ANTUONO(SET_ARGUMENTS)
                else
                    call SET_ANTUONO(SET_ARGUMENTS)
                end if
            case default
                if (with_av) then
                    call SET_AV(SET_ARGUMENTS)
                else
                    call SET_PLAIN(SET_ARGUMENTS)
                end if
            end select
