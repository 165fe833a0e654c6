!> Particle state of the core: one array per field, kept in cell order. `id` travels
!> with each particle through every sort, so callers can always find their particles.
module sph_particles
    use sph_kinds, only: wp
    use sph_codes, only: KIND_FLUID, KIND_WALL, KIND_BODY, KIND_RETIRED
    implicit none
    private

    public :: particle_state_t, KIND_FLUID, KIND_WALL, KIND_BODY, KIND_RETIRED
    public :: allocate_state, permute_state, index_particle_kinds
    public :: append_particle, retire_particle, drop_retired

    !> Every array has room for `capacity` particles, of which 1 .. n are in use: body
    !> laws create particles (append_particle) and retire them (retire_particle) inside
    !> the step loop, and the next cell sort drops the retired (drop_retired).
    type :: particle_state_t
        integer :: n = 0
        integer :: capacity = 0
        ! the id the next created particle gets, and the retired not yet dropped
        integer :: next_id = 0
        integer :: n_retired = 0
        integer :: n_fluid = 0, n_boundary = 0, n_body = 0
        ! fluid particles a body law found inside its body and retired (this call)
        integer :: n_fluid_captured = 0
        real(wp), allocatable :: x(:), y(:), u(:), v(:), rho(:), p(:), m(:)
        ! boundary particles: body-frame reference position and unit normal (into
        ! the fluid), world-frame normal, and acceleration
        real(wp), allocatable :: x_ref(:), y_ref(:), ax(:), ay(:)
        real(wp), allocatable :: normal_ref_x(:), normal_ref_y(:), normal_x(:), normal_y(:)
        ! velocity seen by the laminar viscosity: u for fluid, for boundary particles
        ! the free-slip mirror of the nearby fluid's velocity or its no-slip reversal
        real(wp), allocatable :: u_viscous(:), v_viscous(:)
        ! velocity seen by the artificial viscosity: u for fluid, always the free-slip
        ! mirror for boundary particles (a stabiliser adds no wall friction)
        real(wp), allocatable :: u_slip(:), v_slip(:)
        integer, allocatable :: kind(:), id(:)
        ! the body a body particle belongs to (1, 2, ...), 0 for the others
        integer, allocatable :: body(:)
        ! derived per evaluation
        real(wp), allocatable :: volume(:), fluid_weight(:)
        real(wp), allocatable :: grad_rho_x(:), grad_rho_y(:)
        ! rates of the fluid particles
        real(wp), allocatable :: du(:), dv(:), drho(:)
        ! q^n, kept for the corrector and to restore the last good state
        real(wp), allocatable :: x_old(:), y_old(:), u_old(:), v_old(:), rho_old(:)
        ! positions (in sorted order) of fluid, of all boundary and of body particles
        integer, allocatable :: fluid_index(:), boundary_index(:), body_index(:)
        ! fluid_before(k): fluid particles at sorted positions 1 .. k - 1, so that the
        ! fluid in an index range first..last is fluid_before(last + 1) - fluid_before(first)
        integer, allocatable :: fluid_before(:)
        ! the displacement of the particle shifting (sph_shifting)
        real(wp), allocatable :: shift_x(:), shift_y(:)
        ! 1 for a fluid particle the tensile-instability control treats as inside the
        ! fluid, 0 near the free surface: set after each sort when the control is on
        ! (sph_free_surface, mark_bulk), so not carried by the permutation
        integer, allocatable :: bulk(:)
        ! scratch for permutation
        real(wp), allocatable :: real_scratch(:)
        integer, allocatable :: int_scratch(:)
    end type particle_state_t

contains

    !> Room for n particles; n_active of them in use (all, if absent).
    subroutine allocate_state(state, n, n_active)
        type(particle_state_t), intent(inout) :: state
        integer, intent(in) :: n
        integer, intent(in), optional :: n_active
        state%capacity = n
        state%n = n
        if (present(n_active)) state%n = n_active
        state%n_retired = 0
        allocate (state%x(n), state%y(n), state%u(n), state%v(n), state%rho(n), state%p(n))
        allocate (state%m(n), state%x_ref(n), state%y_ref(n), state%ax(n), state%ay(n))
        allocate (state%normal_ref_x(n), state%normal_ref_y(n))
        allocate (state%normal_x(n), state%normal_y(n))
        allocate (state%u_viscous(n), state%v_viscous(n), state%u_slip(n), state%v_slip(n))
        allocate (state%kind(n), state%id(n), state%body(n))
        allocate (state%volume(n), state%fluid_weight(n))
        allocate (state%grad_rho_x(n), state%grad_rho_y(n))
        allocate (state%du(n), state%dv(n), state%drho(n))
        allocate (state%x_old(n), state%y_old(n), state%u_old(n), state%v_old(n))
        allocate (state%rho_old(n))
        allocate (state%fluid_index(n), state%boundary_index(n), state%body_index(n))
        allocate (state%fluid_before(n + 1))
        allocate (state%real_scratch(n), state%int_scratch(n))
        allocate (state%shift_x(n), state%shift_y(n))
        allocate (state%bulk(n))
        state%bulk = 0
        state%ax = 0.0_wp
        state%ay = 0.0_wp
        state%grad_rho_x = 0.0_wp
        state%grad_rho_y = 0.0_wp
        state%du = 0.0_wp
        state%dv = 0.0_wp
        state%drho = 0.0_wp
    end subroutine allocate_state

    !> Reorder every persistent field by `order` (new position -> old index).
    !> Pressure, rates and q^n are recomputed after each sort, so they are not carried.
    subroutine permute_state(state, order)
        type(particle_state_t), intent(inout) :: state
        integer, intent(in) :: order(:)
        call permute_real(state%x)
        call permute_real(state%y)
        call permute_real(state%u)
        call permute_real(state%v)
        call permute_real(state%rho)
        call permute_real(state%m)
        call permute_real(state%x_ref)
        call permute_real(state%y_ref)
        call permute_real(state%normal_ref_x)
        call permute_real(state%normal_ref_y)
        call permute_real(state%normal_x)
        call permute_real(state%normal_y)
        call permute_real(state%ax)
        call permute_real(state%ay)
        call permute_int(state%kind)
        call permute_int(state%id)
        call permute_int(state%body)
        call index_particle_kinds(state)
    contains
        ! gather into the scratch array, then swap the two allocations: no copy back
        subroutine permute_real(field)
            real(wp), allocatable, intent(inout) :: field(:)
            real(wp), allocatable :: swap(:)
            integer :: k
            !$omp parallel do default(none) shared(state, field, order) private(k) &
            !$omp if (state%n > 20000) &
            !$omp schedule(static)
            do k = 1, state%n
                state%real_scratch(k) = field(order(k))
            end do
            !$omp end parallel do
            call move_alloc(field, swap)
            call move_alloc(state%real_scratch, field)
            call move_alloc(swap, state%real_scratch)
        end subroutine permute_real
        subroutine permute_int(field)
            integer, allocatable, intent(inout) :: field(:)
            integer, allocatable :: swap(:)
            integer :: k
            !$omp parallel do default(none) shared(state, field, order) private(k) &
            !$omp if (state%n > 20000) &
            !$omp schedule(static)
            do k = 1, state%n
                state%int_scratch(k) = field(order(k))
            end do
            !$omp end parallel do
            call move_alloc(field, swap)
            call move_alloc(state%int_scratch, field)
            call move_alloc(swap, state%int_scratch)
        end subroutine permute_int
    end subroutine permute_state

    !> A new particle at position n + 1 with the next id, its fields zero but for the
    !> id; i = 0 if the state is full. The caller sets kind, position and the rest.
    subroutine append_particle(state, i)
        type(particle_state_t), intent(inout) :: state
        integer, intent(out) :: i
        if (state%n >= state%capacity) then
            i = 0
            return
        end if
        state%n = state%n + 1
        i = state%n
        state%x(i) = 0.0_wp
        state%y(i) = 0.0_wp
        state%u(i) = 0.0_wp
        state%v(i) = 0.0_wp
        state%rho(i) = 0.0_wp
        state%p(i) = 0.0_wp
        state%m(i) = 0.0_wp
        state%x_ref(i) = 0.0_wp
        state%y_ref(i) = 0.0_wp
        state%normal_ref_x(i) = 0.0_wp
        state%normal_ref_y(i) = 0.0_wp
        state%normal_x(i) = 0.0_wp
        state%normal_y(i) = 0.0_wp
        state%ax(i) = 0.0_wp
        state%ay(i) = 0.0_wp
        state%kind(i) = KIND_RETIRED
        state%id(i) = state%next_id
        state%body(i) = 0
        state%next_id = state%next_id + 1
    end subroutine append_particle

    !> Mark particle i for removal by the next sort. Until then it must not be
    !> evaluated: retire particles only just before a cell sort.
    subroutine retire_particle(state, i)
        type(particle_state_t), intent(inout) :: state
        integer, intent(in) :: i
        if (state%kind(i) == KIND_RETIRED) return
        state%kind(i) = KIND_RETIRED
        state%n_retired = state%n_retired + 1
    end subroutine retire_particle

    !> Move every retired particle out of 1 .. n (the last particles in use fill the
    !> gaps; the sort that follows restores the order). Nothing to do costs one test.
    subroutine drop_retired(state)
        type(particle_state_t), intent(inout) :: state
        integer :: i
        if (state%n_retired == 0) return
        i = 1
        do while (i <= state%n)
            if (state%kind(i) == KIND_RETIRED) then
                call copy_particle(state, state%n, i)
                state%n = state%n - 1
            else
                i = i + 1
            end if
        end do
        state%n_retired = 0
    end subroutine drop_retired

    !> The persistent fields of particle from into particle to (as permute_state
    !> carries them).
    subroutine copy_particle(state, from, to)
        type(particle_state_t), intent(inout) :: state
        integer, intent(in) :: from, to
        state%x(to) = state%x(from)
        state%y(to) = state%y(from)
        state%u(to) = state%u(from)
        state%v(to) = state%v(from)
        state%rho(to) = state%rho(from)
        state%m(to) = state%m(from)
        state%x_ref(to) = state%x_ref(from)
        state%y_ref(to) = state%y_ref(from)
        state%normal_ref_x(to) = state%normal_ref_x(from)
        state%normal_ref_y(to) = state%normal_ref_y(from)
        state%normal_x(to) = state%normal_x(from)
        state%normal_y(to) = state%normal_y(from)
        state%ax(to) = state%ax(from)
        state%ay(to) = state%ay(from)
        state%kind(to) = state%kind(from)
        state%id(to) = state%id(from)
        state%body(to) = state%body(from)
    end subroutine copy_particle

    !> Rebuild the index lists by kind, the fluid mask used to drop fluid-only terms
    !> without a branch in the pair loop, and the running fluid count.
    subroutine index_particle_kinds(state)
        type(particle_state_t), intent(inout) :: state
        integer :: i
        state%n_fluid = 0
        state%n_boundary = 0
        state%n_body = 0
        do i = 1, state%n
            state%fluid_before(i) = state%n_fluid
            if (state%kind(i) == KIND_RETIRED) then
                state%fluid_weight(i) = 0.0_wp
            else if (state%kind(i) == KIND_FLUID) then
                state%n_fluid = state%n_fluid + 1
                state%fluid_index(state%n_fluid) = i
                state%fluid_weight(i) = 1.0_wp
            else
                state%n_boundary = state%n_boundary + 1
                state%boundary_index(state%n_boundary) = i
                state%fluid_weight(i) = 0.0_wp
                if (state%kind(i) == KIND_BODY) then
                    state%n_body = state%n_body + 1
                    state%body_index(state%n_body) = i
                end if
            end if
        end do
        state%fluid_before(state%n + 1) = state%n_fluid
    end subroutine index_particle_kinds

end module sph_particles
