/* Test-only stand-in for Windows' bcryptprimitives.dll, which Wine 8 lacks.
 *
 * Rust's std (and so the harness and the FMU DLLs) imports ProcessPrng from
 * bcryptprimitives.dll, present on every Windows 10 and later. Wine 8 has no such DLL, so
 * tests/portable puts this shim next to the harness executable; ProcessPrng forwards to
 * advapi32's SystemFunction036 (RtlGenRandom), which Wine implements. The shim is never
 * packed into an FMU. Build: x86_64-w64-mingw32-gcc -shared -O2 -o bcryptprimitives.dll
 * bcryptprimitives.c -ladvapi32 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x40000000u ? 0x40000000u : (ULONG)length;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        length -= n;
    }
    return TRUE;
}
