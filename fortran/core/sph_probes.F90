!> Probes sampled inside the step loop: pressure at a point (Shepard interpolation
!> over the fluid), free-surface elevation on a line, extreme fluid positions in a
!> band (dam-break front, residual column, run-up), the energy budget, and, for a
!> moving body (a sloshing tank), the same probes fixed in the body's frame, the
!> load of the fluid on the body, the power it puts in and its own displacement.
module sph_probes
    use sph_kinds, only: wp
    use sph_codes, only: PROBE_PRESSURE, PROBE_ELEVATION, PROBE_MAX_X, PROBE_MAX_Y, &
        PROBE_KINETIC_ENERGY, PROBE_POTENTIAL_ENERGY, PROBE_ELASTIC_ENERGY, PROBE_BODY_PRESSURE, &
        PROBE_BODY_ELEVATION, PROBE_BODY_RUNUP, PROBE_LOAD_X, PROBE_LOAD_Y, &
        PROBE_LOAD_MOMENT, PROBE_BODY_POWER, PROBE_WORK, PROBE_VISCOUS_DISSIPATION, &
        PROBE_DIFFUSIVE_DISSIPATION, PROBE_BODY_X, PROBE_BODY_Y, PROBE_BODY_THETA, &
        PROBE_WALL_WORK
    use sph_kernels, only: kernel_value, kernel_support_factor
    use sph_scheme, only: scheme_t
    use sph_particles, only: particle_state_t
    use sph_cell_list, only: cell_list_t, neighbour_segments, cell_of_point, MAX_SEGMENTS
    use sph_eos, only: tait_elastic_energy
    use sph_motion, only: motion_t, evaluate_motion, body_to_world, world_to_body, &
                          body_direction, body_point_at
    use sph_loads, only: fluid_load
    implicit none
    private

    public :: probe_set_t, sample_probes, probe_kind_is_valid, probes_track_energy
    public :: probes_take_loads
    public :: PROBE_PRESSURE, PROBE_ELEVATION, PROBE_MAX_X, PROBE_MAX_Y
    public :: PROBE_KINETIC_ENERGY, PROBE_POTENTIAL_ENERGY, PROBE_ELASTIC_ENERGY
    public :: PROBE_BODY_PRESSURE, PROBE_BODY_ELEVATION, PROBE_BODY_RUNUP
    public :: PROBE_LOAD_X, PROBE_LOAD_Y, PROBE_LOAD_MOMENT, PROBE_BODY_POWER
    public :: PROBE_WORK, PROBE_VISCOUS_DISSIPATION, PROBE_DIFFUSIVE_DISSIPATION
    public :: PROBE_BODY_X, PROBE_BODY_Y, PROBE_BODY_THETA, PROBE_WALL_WORK

    type :: probe_set_t
        integer :: n = 0
        ! the kind, and the body (1, 2, ...) whose frame or contour a body probe follows
        integer, allocatable :: kind(:), body(:)
        real(wp), allocatable :: x(:), y(:), param(:)
        real(wp) :: interval = 0.0_wp
        ! sample buffer, filled by the loop and drained by the caller
        integer :: capacity = 0, n_samples = 0
        real(wp), allocatable :: times(:), values(:, :)   ! values(probe, sample)
    end type probe_set_t

contains

    elemental logical function probe_kind_is_valid(kind)
        integer, intent(in) :: kind
        probe_kind_is_valid = kind >= PROBE_PRESSURE .and. kind <= PROBE_WALL_WORK
    end function probe_kind_is_valid

    !> Whether a probe takes the fluid's load on the boundary (the load, the body's
    !> power or work): all of the boundary's, which is one body's only when the run
    !> has one body (a tank), so the facade refuses these probes with several.
    pure logical function probes_take_loads(probes)
        type(probe_set_t), intent(in) :: probes
        probes_take_loads = .false.
        if (probes%n > 0) probes_take_loads = any(probes%kind == PROBE_LOAD_X &
            .or. probes%kind == PROBE_LOAD_Y .or. probes%kind == PROBE_LOAD_MOMENT &
            .or. probes%kind == PROBE_BODY_POWER .or. probes%kind == PROBE_WORK)
    end function probes_take_loads

    !> Whether the step loop must keep the energy budget's time integrals.
    pure logical function probes_track_energy(probes)
        type(probe_set_t), intent(in) :: probes
        probes_track_energy = .false.
        if (probes%n > 0) probes_track_energy = any(probes%kind == PROBE_WORK &
            .or. probes%kind == PROBE_VISCOUS_DISSIPATION &
            .or. probes%kind == PROBE_DIFFUSIVE_DISSIPATION .or. probes%kind == PROBE_WALL_WORK)
    end function probes_track_energy

    !> Append one sample of every probe at time t, if the buffer has room. The rates
    !> (du, dv) must be those of the current state, for the loads; budget holds the
    !> step loop's body work, viscous and diffusive dissipation and wall work up to t.
    subroutine sample_probes(probes, state, cells, scheme, motions, t, budget)
        type(probe_set_t), intent(inout) :: probes
        type(particle_state_t), intent(in) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        type(motion_t), intent(in) :: motions(:)
        real(wp), intent(in) :: t, budget(4)
        ! each body's position and its first two time derivatives
        real(wp) :: q(3, size(motions)), dq(3, size(motions)), ddq(3, size(motions))
        real(wp) :: load(2), moment, position(2), up(2)
        integer :: k, b, sample

        if (probes%n_samples >= probes%capacity) return
        probes%n_samples = probes%n_samples + 1
        sample = probes%n_samples
        probes%times(sample) = t
        do b = 1, size(motions)
            call evaluate_motion(motions(b), t, q(:, b), dq(:, b), ddq(:, b))
        end do
        ! with one body (probes_take_loads): the whole boundary's load, about its pivot
        if (any(probes%kind == PROBE_LOAD_X .or. probes%kind == PROBE_LOAD_Y &
                .or. probes%kind == PROBE_LOAD_MOMENT .or. probes%kind == PROBE_BODY_POWER)) &
            call fluid_load(state, scheme%gravity, motions(1)%pivot + q(1:2, 1), load, moment)
        do k = 1, probes%n
            b = probes%body(k)
            probes%values(k, sample) = probe_value(k, motions(b), q(:, b), dq(:, b))
        end do

    contains

        real(wp) function probe_value(k, motion, q, dq)
            integer, intent(in) :: k
            type(motion_t), intent(in) :: motion
            real(wp), intent(in) :: q(3), dq(3)
            select case (probes%kind(k))
            case (PROBE_PRESSURE)
                probe_value = shepard_pressure(state, cells, scheme, probes%x(k), probes%y(k))
            case (PROBE_ELEVATION)
                probe_value = probes%y(k) + surface_on_line(state, cells, scheme, &
                    [probes%x(k), probes%y(k)], [0.0_wp, 1.0_wp], probes%param(k) - probes%y(k))
            case (PROBE_MAX_X)
                probe_value = band_extreme(state%x, state%y, probes%y(k), probes%param(k))
            case (PROBE_MAX_Y)
                probe_value = band_extreme(state%y, state%x, probes%x(k), probes%param(k))
            case (PROBE_KINETIC_ENERGY, PROBE_POTENTIAL_ENERGY, PROBE_ELASTIC_ENERGY)
                probe_value = fluid_energy(probes%kind(k))
            case (PROBE_BODY_PRESSURE)
                position = body_point_at(motion, t, q, [probes%x(k), probes%y(k)])
                probe_value = shepard_pressure(state, cells, scheme, position(1), position(2))
            case (PROBE_BODY_ELEVATION)
                up = body_direction(q, [0.0_wp, 1.0_wp])
                probe_value = surface_on_line(state, cells, scheme, &
                    body_to_world(motion, q, [probes%x(k), probes%y(k)]), up, probes%param(k))
            case (PROBE_BODY_RUNUP)
                probe_value = body_band_top(motion, q, probes%x(k), probes%param(k))
            case (PROBE_LOAD_X)
                probe_value = load(1)
            case (PROBE_LOAD_Y)
                probe_value = load(2)
            case (PROBE_LOAD_MOMENT)
                probe_value = moment
            case (PROBE_BODY_POWER)
                probe_value = -(load(1) * dq(1) + load(2) * dq(2) + moment * dq(3))
            case (PROBE_WORK)
                probe_value = budget(1)
            case (PROBE_VISCOUS_DISSIPATION)
                probe_value = budget(2)
            case (PROBE_DIFFUSIVE_DISSIPATION)
                probe_value = budget(3)
            case (PROBE_WALL_WORK)
                probe_value = budget(4)
            case (PROBE_BODY_X, PROBE_BODY_Y, PROBE_BODY_THETA)
                probe_value = q(probes%kind(k) - PROBE_BODY_X + 1)
            case default
                probe_value = 0.0_wp
            end select
        end function probe_value

        !> Highest body-frame y of fluid whose body-frame x is in [lo, lo + width];
        !> -huge when the band holds no fluid.
        real(wp) function body_band_top(motion, q, lo, width)
            type(motion_t), intent(in) :: motion
            real(wp), intent(in) :: q(3), lo, width
            real(wp) :: ref(2)
            integer :: j, i
            body_band_top = -huge(1.0_wp)
            do j = 1, state%n_fluid
                i = state%fluid_index(j)
                ref = world_to_body(motion, q, [state%x(i), state%y(i)])
                if (ref(1) >= lo .and. ref(1) <= lo + width) &
                    body_band_top = max(body_band_top, ref(2))
            end do
        end function body_band_top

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
        real(wp) :: support2, sx, sy, dx, dy, r2, vw

        sum_pw = 0.0_wp
        sum_vw = 0.0_wp
        cell = cell_of_point(cells, px, py)
        if (cell == 0) return
        support2 = (kernel_support_factor(scheme%kernel) * scheme%h)**2
#define STENCIL_XI px
#define STENCIL_YI py
#define STENCIL_CELL cell
#include "sph_stencil_pairs.inc"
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

    !> On the segment base + s direction, s in [0, length] (direction a unit vector),
    !> the largest s where the kernel-summed fluid volume fraction sum V_j W reaches
    !> 1/2, scanning down from s = length in steps of h/4; 0 when the line is dry.
    real(wp) function surface_on_line(state, cells, scheme, base, direction, length)
        type(particle_state_t), intent(in) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(in) :: base(2), direction(2), length
        real(wp) :: step, s, fraction, fraction_above, sum_pw
        step = 0.25_wp * scheme%h
        s = length
        fraction_above = 0.0_wp
        surface_on_line = 0.0_wp
        do while (s >= 0.0_wp)
            call kernel_sums(state, cells, scheme, base(1) + s * direction(1), &
                             base(2) + s * direction(2), sum_pw, fraction)
            if (fraction >= 0.5_wp) then
                ! linear interpolation between this point and the one above it
                if (s < length) then
                    surface_on_line = s + step * (fraction - 0.5_wp) &
                        / max(fraction - fraction_above, tiny(1.0_wp))
                else
                    surface_on_line = s
                end if
                return
            end if
            fraction_above = fraction
            s = s - step
        end do
    end function surface_on_line

end module sph_probes
