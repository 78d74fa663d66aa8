#!/usr/bin/python3
"""Training throughput of the paper LSTM, TCN and VRNN in Debian's Python PyTorch, the baseline of
`twh bench synth`'s training lines.

The same networks as core/models at the paper preset, the same batches, MSE loss and Adam
(lr 1e-3): the LSTM of LstmModel.cpp (Linear 184->800, ReLU, Linear 800->800, ReLU, one LSTM
layer 800->600, Linear 600->800, ReLU, Linear 800->136) on 32 windows of 64 frames; the TCN of
TcnModel.cpp (Conv1d 184->2000 k=25, 2000->2000 k=2 dilation 25, k=2 dilation 50, 1x1, 1x1 to
136, ReLU between) on 32 windows of 99 + 32 frames, 32 outputs each; the VRNN of VrnnModel.cpp
(prior, posterior and decoder MLPs of 1000 units on the top hidden state, a 1000-d latent, three
LSTM cells of 1000, MSE plus the KL term) step by step on 32 windows of 32 frames. One warm-up
step, then
the best of --repeats timings of --steps steps. Run it with Debian's interpreter and the
OpenMP passive wait policy, which is Python's best configuration on the 2-core machine:

    OMP_WAIT_POLICY=PASSIVE /usr/bin/python3 scripts/python-training-baseline.py --threads 2 [--arch A]
"""

import argparse
import time

import torch

INPUTS, HIDDEN, RECURRENT, OUTPUTS = 184, 800, 600, 136
BATCH, FRAMES = 32, 64
TCN_CHANNELS, TCN_HISTORY, TCN_STEPS = 2000, 99, 32
VRNN_UNITS, VRNN_LAYERS, VRNN_STEPS = 1000, 3, 32


class LstmNet(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.encoder1 = torch.nn.Linear(INPUTS, HIDDEN)
        self.encoder2 = torch.nn.Linear(HIDDEN, HIDDEN)
        self.lstm = torch.nn.LSTM(HIDDEN, RECURRENT, batch_first=True)
        self.decoder = torch.nn.Linear(RECURRENT, HIDDEN)
        self.out = torch.nn.Linear(HIDDEN, OUTPUTS)

    def forward(self, x):
        encoded = torch.relu(self.encoder2(torch.relu(self.encoder1(x))))
        return self.out(torch.relu(self.decoder(self.lstm(encoded)[0])))


class TcnNet(torch.nn.Module):
    def __init__(self):
        super().__init__()
        c = TCN_CHANNELS
        self.layers = torch.nn.ModuleList([
            torch.nn.Conv1d(INPUTS, c, 25), torch.nn.Conv1d(c, c, 2, dilation=25),
            torch.nn.Conv1d(c, c, 2, dilation=50), torch.nn.Conv1d(c, c, 1)])
        self.out = torch.nn.Conv1d(c, OUTPUTS, 1)

    def forward(self, x):
        x = x.transpose(1, 2)
        for layer in self.layers:
            x = torch.relu(layer(x))
        return self.out(x).transpose(1, 2)


def mlp(first, second, out):
    return torch.nn.Sequential(first, torch.nn.ReLU(), second, torch.nn.ReLU(), out)


class VrnnNet(torch.nn.Module):
    def __init__(self):
        super().__init__()
        u = VRNN_UNITS
        self.prior = mlp(torch.nn.Linear(u + INPUTS, u), torch.nn.Linear(u, u),
                         torch.nn.Linear(u, 2 * u))
        self.encoder = mlp(torch.nn.Linear(u + INPUTS + OUTPUTS, u), torch.nn.Linear(u, u),
                           torch.nn.Linear(u, 2 * u))
        self.decoder = mlp(torch.nn.Linear(u + INPUTS + u, u), torch.nn.Linear(u, u),
                           torch.nn.Linear(u, OUTPUTS))
        self.cells = torch.nn.ModuleList(
            [torch.nn.LSTMCell(INPUTS + OUTPUTS + u if i == 0 else u, u)
             for i in range(VRNN_LAYERS)])

    def forward(self, x, y, eps):
        batch, steps = x.shape[0], x.shape[1]
        state = [(torch.zeros(batch, VRNN_UNITS), torch.zeros(batch, VRNN_UNITS))
                 for _ in self.cells]
        outputs, kls = [], []
        for t in range(steps):
            top = state[-1][0]
            prior_mean, prior_log_var = self.prior(torch.cat([top, x[:, t]], 1)).chunk(2, 1)
            mean, log_var = self.encoder(torch.cat([top, x[:, t], y[:, t]], 1)).chunk(2, 1)
            z = mean + torch.exp(0.5 * log_var) * eps[:, t]
            kls.append(0.5 * (prior_log_var - log_var + (torch.exp(log_var) + (mean - prior_mean)
                              ** 2) / torch.exp(prior_log_var) - 1).sum(1))
            outputs.append(self.decoder(torch.cat([top, x[:, t], z], 1)))
            h = torch.cat([x[:, t], y[:, t], z], 1)
            for i, cell in enumerate(self.cells):
                state[i] = cell(h, state[i])
                h = state[i][0]
        return torch.stack(outputs, 1), torch.stack(kls, 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--arch", choices=["lstm", "tcn", "vrnn"], default="lstm")
    parser.add_argument("--steps", type=int, default=4, help="timed steps per repeat")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(1)
    if args.arch == "lstm":
        net, frames, steps = LstmNet(), FRAMES, FRAMES
    elif args.arch == "tcn":
        net, frames, steps = TcnNet(), TCN_HISTORY + TCN_STEPS, TCN_STEPS
    else:
        net, frames, steps = VrnnNet(), VRNN_STEPS, VRNN_STEPS
    adam = torch.optim.Adam(net.parameters(), lr=1e-3)
    inputs = torch.randn(BATCH, frames, INPUTS)
    targets = torch.randn(BATCH, steps, OUTPUTS)

    def loss_of():
        if args.arch != "vrnn":
            return torch.nn.functional.mse_loss(net(inputs), targets)
        outputs, kls = net(inputs, targets, torch.randn(BATCH, steps, VRNN_UNITS))
        return torch.nn.functional.mse_loss(outputs, targets) + kls.mean() / OUTPUTS

    def step():
        adam.zero_grad()
        loss_of().backward()
        adam.step()

    step()
    best = float("inf")
    for _ in range(args.repeats):
        start = time.perf_counter()
        for _ in range(args.steps):
            step()
        best = min(best, (time.perf_counter() - start) / args.steps)
    print(f"python torch {torch.__version__} {args.arch} train {best:.3f} s/step "
          f"({BATCH} x {steps} frames): {BATCH * steps / best:.0f} frames/s")


if __name__ == "__main__":
    main()
