!> The grouped arrays of the facade (fortran/api/sph_api.f90) to and from the core's
!> types: their lengths and every code and option checked, the scheme set from the
!> option vectors, and the particle state copied in and out. Layouts: sph_codes.
module sph_facade
    use sph_kinds, only: wp
    use sph_codes
    use sph_kernels, only: kernel_is_valid
    use sph_scheme, only: scheme_t
    use sph_particles, only: particle_state_t, allocate_state
    implicit none
    private

    public :: layout_is_valid, options_are_valid, kinds_are_valid
    public :: scheme_from_options, state_from_arrays, state_to_arrays

contains

    pure logical function layout_is_valid(state_real, state_int, int_options, real_options)
        real(wp), intent(in) :: state_real(:, :), real_options(:)
        integer, intent(in) :: state_int(:, :), int_options(:)
        layout_is_valid = size(state_real, 2) == REAL_FIELD_COUNT .and. &
            size(state_int, 2) == INT_FIELD_COUNT .and. &
            size(state_int, 1) == size(state_real, 1) .and. size(state_real, 1) >= 1 .and. &
            size(int_options) == INT_OPTION_COUNT .and. size(real_options) == REAL_OPTION_COUNT
    end function layout_is_valid

    !> The scheme's codes and numbers (the motion's are checked by motion_is_valid, the
    !> probes' by the caller). Every comparison with NaN is false, so NaN is refused.
    pure logical function options_are_valid(int_options, real_options)
        integer, intent(in) :: int_options(INT_OPTION_COUNT)
        real(wp), intent(in) :: real_options(REAL_OPTION_COUNT)
        options_are_valid = .false.
        if (.not. kernel_is_valid(int_options(INT_OPTION_KERNEL))) return
        if (int_options(INT_OPTION_DIFFUSION) < DIFFUSION_OFF .or. &
            int_options(INT_OPTION_DIFFUSION) > DIFFUSION_ANTUONO) return
        if (int_options(INT_OPTION_REINIT) < REINIT_OFF .or. &
            int_options(INT_OPTION_REINIT) > REINIT_MLS) return
        if (int_options(INT_OPTION_REINIT_EVERY) < 1) return
        if (int_options(INT_OPTION_SHIFTING) < SHIFTING_OFF .or. &
            int_options(INT_OPTION_SHIFTING) > SHIFTING_DELTA_PLUS) return
        if (int_options(INT_OPTION_SHIFTING) /= SHIFTING_OFF .and. &
            .not. real_options(REAL_OPTION_DX) > 0) return
        if (int_options(INT_OPTION_WALLS) < WALLS_FREE_SLIP .or. &
            int_options(INT_OPTION_WALLS) > WALLS_NO_SLIP) return
        if (.not. (real_options(REAL_OPTION_VISCOSITY) >= 0 .and. &
                   real_options(REAL_OPTION_VISCOSITY) <= huge(1.0_wp))) return
        if (any(int_options(INT_OPTION_PERIODIC_X:INT_OPTION_PERIODIC_Y) < 0) .or. &
            any(int_options(INT_OPTION_PERIODIC_X:INT_OPTION_PERIODIC_Y) > 1)) return
        if (.not. (real_options(REAL_OPTION_H) > 0 .and. real_options(REAL_OPTION_C0) > 0)) return
        if (.not. (real_options(REAL_OPTION_RHO0) > 0 .and. real_options(REAL_OPTION_GAMMA) > 1)) &
            return
        if (.not. (real_options(REAL_OPTION_ALPHA) >= 0 .and. &
                   real_options(REAL_OPTION_DELTA) >= 0)) return
        if (.not. (real_options(REAL_OPTION_CFL) > 0 .and. &
                   real_options(REAL_OPTION_FORCE_CFL) > 0)) return
        options_are_valid = .true.
    end function options_are_valid

    pure logical function kinds_are_valid(state_int)
        integer, intent(in) :: state_int(:, :)
        kinds_are_valid = all(state_int(:, INT_FIELD_KIND) >= KIND_FLUID .and. &
                              state_int(:, INT_FIELD_KIND) <= KIND_BODY)
    end function kinds_are_valid

    pure subroutine scheme_from_options(scheme, int_options, real_options)
        type(scheme_t), intent(out) :: scheme
        integer, intent(in) :: int_options(INT_OPTION_COUNT)
        real(wp), intent(in) :: real_options(REAL_OPTION_COUNT)
        scheme%kernel = int_options(INT_OPTION_KERNEL)
        scheme%diffusion = int_options(INT_OPTION_DIFFUSION)
        scheme%reinit = int_options(INT_OPTION_REINIT)
        scheme%reinit_every = int_options(INT_OPTION_REINIT_EVERY)
        scheme%h = real_options(REAL_OPTION_H)
        scheme%c0 = real_options(REAL_OPTION_C0)
        scheme%rho0 = real_options(REAL_OPTION_RHO0)
        scheme%gamma = real_options(REAL_OPTION_GAMMA)
        scheme%gravity = [real_options(REAL_OPTION_GRAVITY_X), real_options(REAL_OPTION_GRAVITY_Y)]
        scheme%alpha = real_options(REAL_OPTION_ALPHA)
        scheme%delta = real_options(REAL_OPTION_DELTA)
        scheme%cfl = real_options(REAL_OPTION_CFL)
        scheme%force_cfl = real_options(REAL_OPTION_FORCE_CFL)
        scheme%shifting = int_options(INT_OPTION_SHIFTING)
        scheme%dx = real_options(REAL_OPTION_DX)
        scheme%walls = int_options(INT_OPTION_WALLS)
        scheme%viscosity = real_options(REAL_OPTION_VISCOSITY)
    end subroutine scheme_from_options

    !> Normals are given in the body frame; move_bodies rotates them with a body.
    subroutine state_from_arrays(state, state_real, state_int)
        type(particle_state_t), intent(inout) :: state
        real(wp), intent(in) :: state_real(:, :)
        integer, intent(in) :: state_int(:, :)
        call allocate_state(state, size(state_real, 1))
        state%x = state_real(:, REAL_FIELD_X)
        state%y = state_real(:, REAL_FIELD_Y)
        state%u = state_real(:, REAL_FIELD_U)
        state%v = state_real(:, REAL_FIELD_V)
        state%rho = state_real(:, REAL_FIELD_RHO)
        state%p = state_real(:, REAL_FIELD_P)
        state%m = state_real(:, REAL_FIELD_M)
        state%x_ref = state_real(:, REAL_FIELD_X_REF)
        state%y_ref = state_real(:, REAL_FIELD_Y_REF)
        state%normal_ref_x = state_real(:, REAL_FIELD_NORMAL_X)
        state%normal_ref_y = state_real(:, REAL_FIELD_NORMAL_Y)
        state%normal_x = state%normal_ref_x
        state%normal_y = state%normal_ref_y
        state%kind = state_int(:, INT_FIELD_KIND)
        state%id = state_int(:, INT_FIELD_ID)
    end subroutine state_from_arrays

    subroutine state_to_arrays(state, state_real, state_int)
        type(particle_state_t), intent(in) :: state
        real(wp), intent(inout) :: state_real(:, :)
        integer, intent(inout) :: state_int(:, :)
        state_real(:, REAL_FIELD_X) = state%x
        state_real(:, REAL_FIELD_Y) = state%y
        state_real(:, REAL_FIELD_U) = state%u
        state_real(:, REAL_FIELD_V) = state%v
        state_real(:, REAL_FIELD_RHO) = state%rho
        state_real(:, REAL_FIELD_P) = state%p
        state_real(:, REAL_FIELD_M) = state%m
        state_real(:, REAL_FIELD_X_REF) = state%x_ref
        state_real(:, REAL_FIELD_Y_REF) = state%y_ref
        state_real(:, REAL_FIELD_NORMAL_X) = state%normal_ref_x
        state_real(:, REAL_FIELD_NORMAL_Y) = state%normal_ref_y
        state_int(:, INT_FIELD_KIND) = state%kind
        state_int(:, INT_FIELD_ID) = state%id
    end subroutine state_to_arrays

end module sph_facade
