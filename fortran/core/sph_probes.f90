!> Probes sampled inside the step loop: pressure at a point (Shepard interpolation
!> over the fluid), free-surface elevation on a vertical line, extreme fluid
!> positions in a band (dam-break front, residual column) and the energy budget.
module sph_probes
    use sph_kinds, only: wp
    use sph_kernels, only: kernel_value, kernel_support_factor
    use sph_scheme, only: scheme_t
    use sph_particles, only: particle_state_t
    use sph_cell_list, only: cell_list_t, neighbour_segments, cell_of_point, MAX_SEGMENTS
    use sph_eos, only: tait_elastic_energy
    implicit none
    private

    public :: probe_set_t, sample_probes, probe_kind_is_valid
    public :: PROBE_PRESSURE, PROBE_ELEVATION, PROBE_MAX_X, PROBE_MAX_Y
    public :: PROBE_KINETIC_ENERGY, PROBE_POTENTIAL_ENERGY, PROBE_ELASTIC_ENERGY

    integer, parameter :: PROBE_PRESSURE = 1          ! at (x, y)
    integer, parameter :: PROBE_ELEVATION = 2         ! line x, from y up to param
    integer, parameter :: PROBE_MAX_X = 3             ! max x of fluid with y in [y, y + param]
    integer, parameter :: PROBE_MAX_Y = 4             ! max y of fluid with x in [x, x + param]
    integer, parameter :: PROBE_KINETIC_ENERGY = 5
    integer, parameter :: PROBE_POTENTIAL_ENERGY = 6  ! -sum m g . x
    integer, parameter :: PROBE_ELASTIC_ENERGY = 7    ! sum m e(rho), Tait

    type :: probe_set_t
        integer :: n = 0
        integer, allocatable :: kind(:)
        real(wp), allocatable :: x(:), y(:), param(:)
        real(wp) :: interval = 0.0_wp
        ! sample buffer, filled by the loop and drained by the caller
        integer :: capacity = 0, n_samples = 0
        real(wp), allocatable :: times(:), values(:, :)   ! values(probe, sample)
    end type probe_set_t

contains

    elemental logical function probe_kind_is_valid(kind)
        integer, intent(in) :: kind
        probe_kind_is_valid = kind >= PROBE_PRESSURE .and. kind <= PROBE_ELASTIC_ENERGY
    end function probe_kind_is_valid

    !> Append one sample of every probe at time t, if the buffer has room.
    subroutine sample_probes(probes, state, cells, scheme, t)
        type(probe_set_t), intent(inout) :: probes
        type(particle_state_t), intent(in) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(in) :: t
        integer :: q, sample

        if (probes%n_samples >= probes%capacity) return
        probes%n_samples = probes%n_samples + 1
        sample = probes%n_samples
        probes%times(sample) = t
        do q = 1, probes%n
            probes%values(q, sample) = probe_value(q)
        end do

    contains

        real(wp) function probe_value(q)
            integer, intent(in) :: q
            select case (probes%kind(q))
            case (PROBE_PRESSURE)
                probe_value = shepard_pressure(state, cells, scheme, probes%x(q), probes%y(q))
            case (PROBE_ELEVATION)
                probe_value = surface_elevation(state, cells, scheme, probes%x(q), &
                                                probes%y(q), probes%param(q))
            case (PROBE_MAX_X)
                probe_value = band_extreme(state%x, state%y, probes%y(q), probes%param(q))
            case (PROBE_MAX_Y)
                probe_value = band_extreme(state%y, state%x, probes%x(q), probes%param(q))
            case (PROBE_KINETIC_ENERGY, PROBE_POTENTIAL_ENERGY, PROBE_ELASTIC_ENERGY)
                probe_value = fluid_energy(probes%kind(q))
            case default
                probe_value = 0.0_wp
            end select
        end function probe_value

        !> Energy summed over the fluid, without temporaries: the loop may run often.
        real(wp) function fluid_energy(kind)
            integer, intent(in) :: kind
            integer :: k, i
            fluid_energy = 0.0_wp
            do k = 1, state%n_fluid
                i = state%fluid_index(k)
                select case (kind)
                case (PROBE_KINETIC_ENERGY)
                    fluid_energy = fluid_energy + 0.5_wp * state%m(i) &
                        * (state%u(i)**2 + state%v(i)**2)
                case (PROBE_POTENTIAL_ENERGY)
                    fluid_energy = fluid_energy - state%m(i) &
                        * (scheme%gravity(1) * state%x(i) + scheme%gravity(2) * state%y(i))
                case default
                    fluid_energy = fluid_energy + state%m(i) &
                        * tait_elastic_energy(state%rho(i), scheme%rho0, scheme%c0, scheme%gamma)
                end select
            end do
        end function fluid_energy

        !> max of `along` over fluid particles whose `across` lies in [lo, lo + width];
        !> -huge when the band holds no fluid.
        real(wp) function band_extreme(along, across, lo, width)
            real(wp), intent(in) :: along(:), across(:), lo, width
            integer :: k, i
            band_extreme = -huge(1.0_wp)
            do k = 1, state%n_fluid
                i = state%fluid_index(k)
                if (across(i) >= lo .and. across(i) <= lo + width) &
                    band_extreme = max(band_extreme, along(i))
            end do
        end function band_extreme

    end subroutine sample_probes

    !> Sum over fluid neighbours of (f_j V_j W, V_j W) at a point.
    subroutine kernel_sums(state, cells, scheme, px, py, sum_pw, sum_vw)
        type(particle_state_t), intent(in) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(in) :: px, py
        real(wp), intent(out) :: sum_pw, sum_vw
        integer :: j, s, n_segments, cell
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        real(wp) :: support2, dx, dy, r2, vw

        sum_pw = 0.0_wp
        sum_vw = 0.0_wp
        cell = cell_of_point(cells, px, py)
        if (cell == 0) return
        support2 = (kernel_support_factor(scheme%kernel) * scheme%h)**2
        call neighbour_segments(cells, cell, n_segments, first, last, shift_x, shift_y)
        do s = 1, n_segments
            do j = first(s), last(s)
                dx = px - shift_x(s) - state%x(j)
                dy = py - shift_y(s) - state%y(j)
                r2 = dx * dx + dy * dy
                if (r2 >= support2) cycle
                vw = kernel_value(scheme%kernel, sqrt(r2), scheme%h) * state%volume(j) &
                    * state%fluid_weight(j)
                sum_pw = sum_pw + state%p(j) * vw
                sum_vw = sum_vw + vw
            end do
        end do
    end subroutine kernel_sums

    real(wp) function shepard_pressure(state, cells, scheme, px, py)
        type(particle_state_t), intent(in) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(in) :: px, py
        real(wp) :: sum_pw, sum_vw
        call kernel_sums(state, cells, scheme, px, py, sum_pw, sum_vw)
        shepard_pressure = 0.0_wp
        if (sum_vw > 0.0_wp) shepard_pressure = sum_pw / sum_vw
    end function shepard_pressure

    !> Highest point of the line x = px, y in [y_lo, y_hi], where the kernel-summed
    !> fluid volume fraction sum V_j W reaches 1/2, scanning down in steps of h/4;
    !> y_lo when the line is dry.
    real(wp) function surface_elevation(state, cells, scheme, px, y_lo, y_hi)
        type(particle_state_t), intent(in) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(in) :: px, y_lo, y_hi
        real(wp) :: step, y, fraction, fraction_above, sum_pw
        step = 0.25_wp * scheme%h
        y = y_hi
        fraction_above = 0.0_wp
        surface_elevation = y_lo
        do while (y >= y_lo)
            call kernel_sums(state, cells, scheme, px, y, sum_pw, fraction)
            if (fraction >= 0.5_wp) then
                ! linear interpolation between this point and the one above it
                if (y < y_hi) then
                    surface_elevation = y + step * (fraction - 0.5_wp) &
                        / max(fraction - fraction_above, tiny(1.0_wp))
                else
                    surface_elevation = y
                end if
                return
            end if
            fraction_above = fraction
            y = y - step
        end do
    end function surface_elevation

end module sph_probes
