/* ARM semihosting (bkpt 0xab on M-profile): the self-test's only I/O. Under
 * qemu-system-arm it needs -semihosting-config enable=on,target=native. */
#ifndef MALT_SELFTEST_SEMIHOST_H
#define MALT_SELFTEST_SEMIHOST_H

#ifdef __cplusplus
extern "C" {
#endif

/** SYS_WRITE0: write a NUL-terminated string to the host console. */
void semihost_write(const char* text);
/** SYS_EXIT: end the simulation. The 32-bit call carries only a reason, so
 *  QEMU exits 0 for ADP_Stopped_ApplicationExit and 1 for anything else. */
__attribute__((noreturn)) void semihost_exit(int success);

#ifdef __cplusplus
}
#endif

#endif
