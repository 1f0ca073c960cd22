/* Self-test helper for the canvm harness, run inside the guest.
 *
 * Opens two raw SocketCAN sockets on one interface, sends frames on one and
 * receives them on the other, and prints the send-to-receive latency. It is
 * built on the host as an ordinary dynamically linked program, so running it
 * also proves that --binary brings the right shared libraries along.
 *
 * Under qemu TCG the latencies are upper bounds: emulation is slow and the
 * guest's clock jitters. Usage: can_socket_probe IFNAME [COUNT]
 */
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

static int open_bound(const char *ifname) {
  int s = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (s < 0) { perror("socket(PF_CAN)"); exit(1); }
  struct sockaddr_can addr = {.can_family = AF_CAN, .can_ifindex = (int)if_nametoindex(ifname)};
  if (addr.can_ifindex == 0) { perror("if_nametoindex"); exit(1); }
  if (bind(s, (struct sockaddr *)&addr, sizeof addr) < 0) { perror("bind"); exit(1); }
  struct timeval tv = {.tv_sec = 5};  /* a lost frame must fail, not hang */
  setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return s;
}

static double now_us(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec / 1e3;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv) {
  if (argc < 2) { fprintf(stderr, "usage: %s IFNAME [COUNT]\n", argv[0]); return 2; }
  int count = argc > 2 ? atoi(argv[2]) : 1000;
  if (count < 1) count = 1;
  int tx = open_bound(argv[1]), rx = open_bound(argv[1]);
  double *lat = calloc((size_t)count, sizeof *lat);
  for (int i = 0; i < count; i++) {
    struct can_frame out = {.can_id = 0x321, .can_dlc = 4, .data = {1, 2, 3, (unsigned char)i}}, in;
    double t0 = now_us();
    if (write(tx, &out, sizeof out) != sizeof out) { perror("write"); return 1; }
    if (read(rx, &in, sizeof in) != sizeof in) { perror("read"); return 1; }
    lat[i] = now_us() - t0;
    if (in.can_id != out.can_id || memcmp(in.data, out.data, 4) != 0) {
      fprintf(stderr, "frame %d came back different\n", i);
      return 1;
    }
  }
  qsort(lat, (size_t)count, sizeof *lat, cmp_double);
  printf("probe: %d frames ok on %s; send->receive latency us: median %.1f p99 %.1f max %.1f\n",
         count, argv[1], lat[count / 2], lat[count * 99 / 100], lat[count - 1]);
  return 0;
}
