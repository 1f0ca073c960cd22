/* Bare-metal start-up for the Cortex-M4F self-test on MPS2 AN386 (QEMU
 * mps2-an386): vector table, reset handler, fault trap and semihosting. */
#include <stdint.h>

#include "semihost.h"

/* Symbols of mps2_an386.ld. */
extern uint32_t __stack_top[];
extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);

int main(void);
void Reset_Handler(void);
void Fault_Handler(void);

enum {
  SYS_WRITE0 = 0x04,
  SYS_EXIT = 0x18,
  ADP_Stopped_RunTimeErrorUnknown = 0x20023,
  ADP_Stopped_ApplicationExit = 0x20026,
};

static int semihost_call(int op, const void* arg) {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void semihost_write(const char* text) { (void)semihost_call(SYS_WRITE0, text); }

void semihost_exit(int success) {
  /* 32-bit SYS_EXIT takes the reason itself in r1, not a parameter block. */
  const uintptr_t reason = success ? ADP_Stopped_ApplicationExit : ADP_Stopped_RunTimeErrorUnknown;
  (void)semihost_call(SYS_EXIT, (const void*)reason);
  for (;;) {
  }
}

/* Cortex-M vector table: initial stack pointer, then the 15 system
 * exceptions. The self-test enables no interrupt, so no IRQ entries. */
struct vector_table {
  uint32_t* initial_sp;
  void (*handler[15])(void);
};

__attribute__((section(".isr_vector"), used)) static const struct vector_table vectors = {
    __stack_top,
    {
        Reset_Handler,
        Fault_Handler, /* NMI */
        Fault_Handler, /* HardFault */
        Fault_Handler, /* MemManage */
        Fault_Handler, /* BusFault */
        Fault_Handler, /* UsageFault (e.g. an FP instruction with the FPU off) */
        0, 0, 0, 0,    /* reserved */
        Fault_Handler, /* SVCall */
        Fault_Handler, /* DebugMonitor */
        0,             /* reserved */
        Fault_Handler, /* PendSV */
        Fault_Handler, /* SysTick */
    },
};

/* A fault must end the run with a failure, not hang until qemu's timeout. */
void Fault_Handler(void) {
  semihost_write("selftest: FAIL (processor fault)\n");
  semihost_exit(0);
}

void Reset_Handler(void) {
  /* Grant full access to CP10/CP11 (the FPU) before any FP instruction:
   * the rest of the program is hard-float. Nothing above uses the FPU. */
  volatile uint32_t* const cpacr = (volatile uint32_t*)0xE000ED88u;
  *cpacr |= (0xFu << 20);
  __asm__ volatile("dsb\n\tisb" ::: "memory");

  /* .data is loaded behind the code; copy it into RAM, then clear .bss. */
  const uint32_t* src = __data_load;
  for (uint32_t* dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
  /* Static constructors (none today, but C++ may add some). */
  for (void (**ctor)(void) = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();

  semihost_exit(main() == 0);
}
