!> Working precision for the whole core: C double, so that f2py and Python agree.
module sph_kinds
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    implicit none
    private

    public :: wp, ip

    integer, parameter :: wp = c_double
    integer, parameter :: ip = c_int

end module sph_kinds
