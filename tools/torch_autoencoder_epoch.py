#!/usr/bin/env python3
"""Times one epoch of the paper's auto-encoder in PyTorch, to set beside ruda's.

The network, batch size, optimiser, loss, split and scaling are ruda's (qd/nn/autoencoder_net.h,
qd/nn/conv_autoencoder.h): Conv1d 18->128 k3, Conv1d 128->128 k3, Linear 3328->256, Linear
256->10, Linear 10->256, Linear 256->3072, three ConvTranspose1d back to 18 x 30, ReLUs; Adam
(lr 1e-3), MSE, batches of --batch rows in a fresh order every epoch (20000 by default, as a
ruda run: the whole training split in one step; --batch 128 for ruda's earlier mini-batches), a
fresh 75/25 train/validation split every epoch, features z-scored once (std + 1e-3). An epoch is
the training steps and the validation pass. Prints each epoch's seconds and their median.

OpenBLAS built with its own threads (Debian's libopenblas0-pthread) starts them inside
PyTorch's OpenMP threads: measured here, an epoch took 21-26 s at 2 threads instead of 2.4 s.
The script sets OPENBLAS_NUM_THREADS (--blas-threads, 1 by default) before PyTorch loads it, so
that the threads are PyTorch's (torch.set_num_threads).

ruda's side on the same work (5000 random rows, the same epochs and threads), with where the
time goes per layer:
  build/ruda bench --encoder --rows 5000 --epochs 5 --threads 2 [--batch 20000]
Not part of CI: needs python3-torch (and libopenblas0-pthread or another BLAS).

  tools/torch_autoencoder_epoch.py [--rows 5000] [--epochs 5] [--threads 2] [--batch 20000]
                                   [--npy rows.npy]
"""

import argparse
import os
import statistics
import time

CHANNELS, LENGTH, FILTERS, KERNEL, HIDDEN, LATENT = 18, 30, 128, 3, 256, 10


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--rows", type=int, default=5000, help="random rows when no --npy")
    p.add_argument("--npy", help="rows to train on: (n, 540) or (n, 18, 30)")
    p.add_argument("--epochs", type=int, default=5)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--blas-threads", type=int, default=1, help="OPENBLAS_NUM_THREADS")
    p.add_argument("--batch", type=int, default=20000)
    p.add_argument("--seed", type=int, default=1)
    return p.parse_args()


ARGS = parse_args()
# before PyTorch loads OpenBLAS, which reads it then
os.environ["OPENBLAS_NUM_THREADS"] = str(ARGS.blas_threads)
import numpy as np  # noqa: E402
import torch  # noqa: E402
from torch import nn  # noqa: E402


def network():
    l2 = LENGTH - 2 * (KERNEL - 1)  # after the two convolutions: 26
    d0 = LENGTH - 3 * (KERNEL - 1)  # before the three transposed ones: 24
    return nn.Sequential(
        nn.Conv1d(CHANNELS, FILTERS, KERNEL), nn.ReLU(),
        nn.Conv1d(FILTERS, FILTERS, KERNEL), nn.ReLU(),
        nn.Flatten(), nn.Linear(FILTERS * l2, HIDDEN), nn.ReLU(),
        nn.Linear(HIDDEN, LATENT),
        nn.Linear(LATENT, HIDDEN), nn.ReLU(),
        nn.Linear(HIDDEN, FILTERS * d0), nn.ReLU(),
        nn.Unflatten(1, (FILTERS, d0)),
        nn.ConvTranspose1d(FILTERS, FILTERS, KERNEL), nn.ReLU(),
        nn.ConvTranspose1d(FILTERS, FILTERS, KERNEL), nn.ReLU(),
        nn.ConvTranspose1d(FILTERS, CHANNELS, KERNEL))


def load_rows(args):
    if args.npy:
        rows = np.load(args.npy).astype(np.float32).reshape(-1, CHANNELS * LENGTH)
    else:
        rows = np.random.default_rng(args.seed).uniform(-1, 1, (args.rows, CHANNELS * LENGTH))
    # ruda's FeatureScaling: population std, + 1e-3
    rows = (rows - rows.mean(0)) / (rows.std(0) + 1e-3)
    return torch.from_numpy(rows.astype(np.float32)).reshape(-1, CHANNELS, LENGTH)


def epoch(net, opt, x, batch, validation_share):
    n = x.shape[0]
    order = torch.randperm(n)
    n_val = round(validation_share * n)
    validation, train = order[:n_val], order[n_val:]
    train = train[torch.randperm(len(train))]
    loss_fn = nn.MSELoss()
    for b in range(0, len(train), batch):
        xb = x[train[b:b + batch]]
        opt.zero_grad()
        loss_fn(net(xb), xb).backward()
        opt.step()
    with torch.no_grad():
        xv = x[validation]
        return loss_fn(net(xv), xv).item()


def main(args):
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    x = load_rows(args)
    net = network()
    opt = torch.optim.Adam(net.parameters(), lr=1e-3, betas=(0.9, 0.999), eps=1e-8)
    seconds = []
    for e in range(args.epochs):
        t0 = time.perf_counter()
        val = epoch(net, opt, x, args.batch, 0.25)
        seconds.append(time.perf_counter() - t0)
        print(f"epoch {e + 1}: {seconds[-1]:.3f} s, validation loss {val:.5f}")
    print(f"torch {torch.__version__}, {args.threads} threads (OpenBLAS {args.blas_threads}), "
          f"{x.shape[0]} rows: median {statistics.median(seconds):.3f} s an epoch, "
          f"mean {statistics.mean(seconds):.3f}")


if __name__ == "__main__":
    main(ARGS)
