#pragma once

namespace passage::core {

/// Keeps freed memory in the process for the next allocation instead of
/// handing it back to the system at once. Called once by a program's main()
/// (passage, passage-cli), never by the library: it sets the process's
/// allocator.
///
/// glibc gives every freed block above its mmap threshold back to the
/// kernel, and the next one of that size comes back as fresh pages that the
/// kernel zeroes one fault at a time. The bucket search's slot arrays are
/// about a megabyte a node, and the fuel–ETA curve runs a few hundred
/// searches, so `passage-cli plan --eta-curve 200:280:1` on the paper case
/// made 380 000–635 000 page faults and took 4.2–6.7 s, against 1.1 s with
/// the freed blocks kept (18 000 faults; 112 MB peak instead of 105 MB).
///
/// Blocks up to 32 MB (glibc's largest mmap threshold) are taken from the
/// heap, and a free heap top is kept up to 256 MB. No effect on other C
/// libraries.
void keepFreedMemoryForReuse();

} // namespace passage::core
