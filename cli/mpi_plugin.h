// The C interface of librotorad_mpi.so, the plugin that holds every call into MPI, opened by the
// sweep runner (cli/sweep_runner.cpp) only when `rotorad sweep` runs under an MPI launcher, so that
// no other command loads libmpi (and with it OpenMPI's curl, Kerberos, LDAP and GnuTLS). It is a
// thin transport over MPI_COMM_WORLD: bytes and ints only; the runner's logic stays in the command.
// Every function returns MPI's error code (0 = MPI_SUCCESS).
#pragma once

extern "C" {

struct rotorad_mpi_api {
  // MPI_Init unless initialized; this process's rank and the world's size
  int (*init)(int* rank, int* size);
  // MPI_Finalize unless finalized
  int (*finalize)(void);
  // rank 0's `count` bytes (or ints, or one long long) into every rank's buffer
  int (*bcast_bytes)(void* data, int count);
  int (*bcast_int)(int* value);
  int (*bcast_long_long)(long long* value);
  // `count` bytes to rank `dest` with `tag`
  int (*send)(const void* data, int count, int dest, int tag);
  // a message from any rank: blocking (MPI_Probe) or not (MPI_Iprobe: *found 0 when none); its
  // source, tag and size in bytes
  int (*probe)(int blocking, int* found, int* source, int* tag, int* count);
  // the message probed
  int (*recv)(void* data, int count, int source, int tag);
};

// The table (static storage).
const rotorad_mpi_api* rotorad_mpi_plugin(void);
typedef const rotorad_mpi_api* (*rotorad_mpi_plugin_t)(void);

}  // extern "C"
